#!/usr/bin/env bash
# The README's first command (or another) on a fresh Debian 12, timed end to end: a minimal
# Debian 12 system in a chroot (debootstrap --variant=minbase, installed on demand), a clone of
# this repository's committed HEAD, then `bash scripts/quickstart.sh` (default) or the given
# command, run inside. Prints the wall time of the package installation and of the command.
# Needs root, network access to deb.debian.org, and about 6 GB of disk in DIR.
#   sudo bash scripts/fresh_debian_check.sh [-d DIR] [COMMAND ...]
# Example: sudo bash scripts/fresh_debian_check.sh -d /tmp/fresh bash scripts/run_tests.sh
set -euo pipefail
cd "$(dirname "$0")/.."
dir=/tmp/pscreep-fresh-debian
while getopts "d:" o; do
  case $o in d) dir=$OPTARG ;; *) sed -n 2,8p "$0"; exit 2 ;; esac
done
shift $((OPTIND - 1))
command=${*:-bash scripts/quickstart.sh}
[ "$(id -u)" -eq 0 ] || { echo "fresh_debian_check: run as root (debootstrap and chroot)" >&2; exit 2; }
[ -e "$dir" ] && { echo "fresh_debian_check: $dir exists; give a new directory with -d" >&2; exit 2; }
command -v debootstrap > /dev/null || apt-get install -y -q debootstrap > /dev/null

root=$dir/bookworm
mkdir -p "$dir"
echo "fresh_debian_check: a minimal Debian 12 in $root"
debootstrap --variant=minbase bookworm "$root" http://deb.debian.org/debian > "$dir/debootstrap.log"
cat > "$root/etc/apt/sources.list" <<'EOF'
deb http://deb.debian.org/debian bookworm main
deb http://deb.debian.org/debian bookworm-updates main
deb http://deb.debian.org/debian-security bookworm-security main
EOF
cp /etc/resolv.conf "$root/etc/resolv.conf"
git clone -q . "$root/root/pscreep"
unmount() { for m in dev sys proc; do mountpoint -q "$root/$m" && umount "$root/$m"; done; }
trap unmount EXIT
mount -t proc proc "$root/proc"
mount --bind /dev "$root/dev"
mount --bind /sys "$root/sys"

run() {  # LABEL COMMAND: runs COMMAND in the clone inside the chroot, prints its wall time
  local label=$1 start=$SECONDS
  shift
  chroot "$root" /bin/bash -c "cd /root/pscreep && $*" > "$dir/$label.log" 2>&1 ||
    { echo "fresh_debian_check: '$*' failed after $((SECONDS - start)) s (log: $dir/$label.log)"; exit 1; }
  echo "fresh_debian_check: '$*' took $((SECONDS - start)) s (log: $dir/$label.log)"
}
total=$SECONDS
run install bash scripts/install_dependencies.sh
run command "$command"
echo "fresh_debian_check: both took $((SECONDS - total)) s; the clone is $root/root/pscreep"
