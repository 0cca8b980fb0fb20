# Yade: the dry protocol of pscreep's aggregate preparation and compaction, from the same loose
# cloud, for scripts/yade_compare.sh. Run as
#   yade -n -x -j 1 scripts/yade_dry_compaction.py cloud.csv out.json [key=value ...]
# cloud.csv is written by pscreep_export_cloud (header "# box_side_m = L, ...", then x,y,z,r).
#
# Model: frictionless Hertz spheres (FrictMat, friction 0; Ip2_FrictMat_FrictMat_MindlinPhys,
# Law2_ScGeom_MindlinPhys_Mindlin), quartz E = 94.5 GPa, nu = 0.074, density 2648 kg/m^3, in a
# box of six rigid Box walls whose stresses are servo-controlled by TriaxialStressController.
# Protocol (pscreep's): stress control to the jamming pressure (0.1 MPa), `cycles` cycles of
# loading to p_max and unloading to p_unload in `increments` equal steps per branch, then the
# compaction pressures. Every stage runs until utils.unbalancedForce() < `unbalanced` and every
# wall stress is within `stress_tol` (relative) of the target.
#
# Grain-wall contacts: Yade's Box-Sphere geometry passes radius1 = radius2 = r, so the Mindlin
# law uses R = r/2 and the modulus of two deformable bodies, i.e. the contact of a grain with its
# mirror image. pscreep's wall is a rigid flat (R = r, E* = E/(1 - nu^2)). The wall material is
# chosen so that the Yade force is exactly pscreep's: E_w = E and a formal Poisson ratio nu_w with
# 1 - nu_w^2 = (1 - nu^2)(1/sqrt(2) - 1) (checked on the first wall contact). It only enters the
# normal Hertz coefficient (no friction, so the shear stiffness does not act).
import json
import math
import os
import resource
import sys
import time

from yade import utils

E, NU, RHO = 94.5e9, 0.074, 2648.0
OPTIONS = {
    "damping": 0.3,          # NewtonIntegrator (Cundall non-viscous) damping
    "density_scaling": 1,    # 1: GlobalStiffnessTimeStepper + NewtonIntegrator densityScaling
    "safety": 0.8,           # time-step safety factor (GlobalStiffnessTimeStepper)
    "unbalanced": 1e-3,      # utils.unbalancedForce() threshold of every stage
    "stress_tol": 1e-3,      # relative tolerance on every wall stress
    "p_jam": 1e5, "p_max": 120e6, "p_unload": 1e6,
    "cycles": 2, "increments": 6,
    "pressures": "40e6,80e6,120e6",
    "wall_speed": 1.0,       # m/s, maximum wall speed of the servo (loose phase)
    "check_every": 100,      # steps between convergence checks
    "max_steps_stage": 4000000,
    "verbose": 0,            # 1: a progress line at every check
    "progress_every": 20000, # steps between progress lines (so a stopped run shows how far it got)
}


def parse_options(argv):
    opts = dict(OPTIONS)
    for a in argv:
        key, _, value = a.partition("=")
        if key not in opts or not value:
            sys.exit("yade_dry_compaction.py: unknown or empty option '%s' (known: %s)" % (a, ", ".join(opts)))
        opts[key] = value if key == "pressures" else type(OPTIONS[key])(float(value))
    opts["pressures"] = [float(p) for p in str(opts["pressures"]).split(",")]
    return opts


def read_cloud(path):
    with open(path) as f:
        header = f.readline()
        if not header.startswith("# box_side_m = "):
            sys.exit("yade_dry_compaction.py: %s: first line is not '# box_side_m = L, ...'" % path)
        L = float(header.split("=")[1].split(",")[0])
        f.readline()
        spheres = [tuple(float(v) for v in line.split(",")) for line in f if line.strip()]
    return L, spheres


def build_scene(L, spheres, opts):
    nu_w = math.sqrt(1. + (1. - NU ** 2) * (1. - 1. / math.sqrt(2.)))
    O.materials.append(FrictMat(young=E, poisson=NU, frictionAngle=0., density=RHO, label="grains"))
    O.materials.append(FrictMat(young=E, poisson=nu_w, frictionAngle=0., density=RHO, label="walls"))
    # Thick walls (0.1 L): a sphere cannot pass through them; their inner faces are the planes
    # x = 0, x = L, ... of pscreep's box.
    t = 0.1 * L
    walls = [utils.box(center=c, extents=e, fixed=True, wire=True, material="walls")
             for c, e in wall_geometry(L, t)]
    wall_ids = O.bodies.append(walls)  # 0..5: x-, x+, y-, y+, z-, z+ (TriaxialStressController's order)
    ids = [O.bodies.append(utils.sphere((x, y, z), r, material="grains")) for x, y, z, r in spheres]
    triax = TriaxialStressController(stressMask=7, internalCompaction=False, thickness=t,
                                     max_vel=opts["wall_speed"], label="triax")
    dt0 = opts["safety"] * utils.PWaveTimeStep()
    scaling = bool(opts["density_scaling"])
    O.engines = [
        ForceResetter(),
        InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Box_Aabb()]),
        InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Box_Sphere_ScGeom()],
                        [Ip2_FrictMat_FrictMat_MindlinPhys()],
                        [Law2_ScGeom_MindlinPhys_Mindlin()]),
        GlobalStiffnessTimeStepper(timestepSafetyCoefficient=opts["safety"], timeStepUpdateInterval=100,
                                   defaultDt=dt0, densityScaling=scaling, targetDt=dt0, label="gsts"),
        triax,
        NewtonIntegrator(damping=opts["damping"], gravity=(0, 0, 0)),
    ]
    O.dt = dt0
    return wall_ids, ids, nu_w, dt0


def wall_geometry(L, t):
    """Centres and half-extents of the walls x-, x+, y-, y+, z-, z+ (TriaxialStressController's
    ids 0..5) with inner faces on the box [0, L]^3, 1.5 L wide."""
    h, w = 0.5 * t, 0.75 * L
    out = []
    for axis in range(3):
        for side in (0, 1):
            c, e = [0.5 * L] * 3, [w] * 3
            c[axis], e[axis] = (-h if side == 0 else L + h), h
            out.append((Vector3(*c), Vector3(*e)))
    return out


def box_sides(wall_ids):
    """Distances between the inner faces of opposite walls."""
    b = [O.bodies[i] for i in wall_ids]
    return [(b[2 * k + 1].state.pos[k] - b[2 * k + 1].shape.extents[k]) -
            (b[2 * k].state.pos[k] + b[2 * k].shape.extents[k]) for k in range(3)]


def wall_pressures(wall_ids):
    Lx, Ly, Lz = box_sides(wall_ids)
    area = [Ly * Lz, Ly * Lz, Lx * Lz, Lx * Lz, Lx * Ly, Lx * Ly]
    f = [abs(O.forces.f(w)[k // 2]) for k, w in enumerate(wall_ids)]
    return [f[k] / area[k] for k in range(6)]


def contact_statistics(wall_ids, ids, sphere_volume):
    walls = set(wall_ids)
    neighbours = {i: [] for i in ids}
    gg = gw = 0
    for c in O.interactions:
        if not c.isReal or c.phys.normalForce.norm() <= 0.:
            continue
        a, b = c.id1, c.id2
        if a in walls or b in walls:
            gw += 1
            neighbours[b if a in walls else a].append(-1)
        else:
            gg += 1
            neighbours[a].append(b)
            neighbours[b].append(a)
    # Rattlers as in pscreep: fewer than 4 contacts (walls count), removed iteratively.
    active = set(ids)
    while True:
        drop = {i for i in active if sum(1 for j in neighbours[i] if j == -1 or j in active) < 4}
        if not drop:
            break
        active -= drop
    z_wo = (sum(sum(1 for j in neighbours[i] if j == -1 or j in active) for i in active) / len(active)
            if active else 0.)
    Lx, Ly, Lz = box_sides(wall_ids)
    p = wall_pressures(wall_ids)
    return {"porosity": 1. - sphere_volume / (Lx * Ly * Lz), "box_sides": [Lx, Ly, Lz],
            "grain_grain_contacts": gg, "grain_wall_contacts": gw, "contacts": gg + gw,
            "coordination": (2. * gg + gw) / len(ids), "coordination_without_rattlers": z_wo,
            "rattlers": len(ids) - len(active),
            "p_x": 0.5 * (p[0] + p[1]), "p_y": 0.5 * (p[2] + p[3]), "p_z": 0.5 * (p[4] + p[5]),
            "pressure": sum(p) / 6.,
            "max_unbalanced_force": max(O.forces.f(i).norm() for i in ids),
            "mean_contact_force": (sum(c.phys.normalForce.norm() for c in O.interactions if c.isReal)
                                   / max(1, gg + gw))}


def equilibrate(target, wall_ids, opts, loose=False):
    """Runs until equilibrium at `target`; a loose stage (jamming) only needs the wall stresses
    within 5 % (as pscreep's jamming, which does not relax loose states to equilibrium)."""
    triax.goal1 = triax.goal2 = triax.goal3 = -target  # Yade: compression is negative
    start = O.iter
    while True:
        O.run(opts["check_every"], True)
        p = wall_pressures(wall_ids)
        unb = utils.unbalancedForce()
        if opts["verbose"] or (O.iter - start) % opts["progress_every"] < opts["check_every"]:
            print("  step %d (stage %d)  p/target %s  unbalanced %.2e  dt %.2e  L %s" % (
                O.iter, O.iter - start, ["%.3f" % (q / target) for q in p], unb, O.dt,
                ["%.4e" % s for s in box_sides(wall_ids)]), flush=True)
        stress_error = max(abs(q - target) for q in p) / target
        if loose and stress_error < 0.05:
            return O.iter - start, unb
        if unb < opts["unbalanced"] and stress_error < opts["stress_tol"]:
            return O.iter - start, unb
        if O.iter - start > opts["max_steps_stage"]:
            raise RuntimeError("stage p = %g Pa: no equilibrium after %d steps (unbalanced %g)"
                               % (target, O.iter - start, unb))


def check_contact_law(wall_ids, nu_w):
    """The Hertz coefficient Yade uses must be pscreep's, for one grain-grain and one grain-wall contact."""
    checked = {}
    for c in O.interactions:
        if not c.isReal:
            continue
        wall = c.id1 in wall_ids or c.id2 in wall_ids
        kind = "grain_wall" if wall else "grain_grain"
        if kind in checked:
            continue
        if wall:
            r = O.bodies[c.id2 if c.id1 in wall_ids else c.id1].shape.radius
            expected = 4. / 3. * E / (1. - NU ** 2) * math.sqrt(r)  # rigid flat, R = r
        else:
            r1, r2 = O.bodies[c.id1].shape.radius, O.bodies[c.id2].shape.radius
            expected = 4. / 3. * E / (2. * (1. - NU ** 2)) * math.sqrt(r1 * r2 / (r1 + r2))
        checked[kind] = c.phys.kno / expected - 1.
    for kind, err in checked.items():
        if abs(err) > 1e-12:
            raise RuntimeError("%s Hertz coefficient differs from pscreep's by %g (relative)" % (kind, err))
    return checked


def main():
    if len(sys.argv) < 3:
        sys.exit("usage: yade -n -x -j 1 yade_dry_compaction.py cloud.csv out.json [key=value ...]")
    opts = parse_options(sys.argv[3:])
    L, spheres = read_cloud(sys.argv[1])
    wall_ids, ids, nu_w, dt0 = build_scene(L, spheres, opts)
    sphere_volume = sum(4. / 3. * math.pi * s[3] ** 3 for s in spheres)
    t0, c0 = time.time(), resource.getrusage(resource.RUSAGE_SELF)
    stages, law_check = [], None
    m, lo, hi = opts["increments"], opts["p_unload"], opts["p_max"]
    path = [("jammed", opts["p_jam"])]
    for c in range(1, opts["cycles"] + 1):
        path += [("load %d" % c, lo + (hi - lo) * k / m) for k in range(1, m + 1)]
        path += [("unload %d" % c, hi - (hi - lo) * k / m) for k in range(1, m + 1)]
    path += [("compaction", p) for p in opts["pressures"]]
    for label, p in path:
        ts = time.time()
        steps, unb = equilibrate(p, wall_ids, opts, loose=(label == "jammed"))
        if law_check is None:
            law_check = check_contact_law(wall_ids, nu_w)
        rec = contact_statistics(wall_ids, ids, sphere_volume)
        rec.update({"stage": label, "target_pressure": p, "steps": steps, "unbalanced_force": unb,
                    "dt": O.dt, "seconds": time.time() - ts})
        stages.append(rec)
        write_result(sys.argv[2], ids, L, opts, dt0, nu_w, law_check, stages, t0, c0, complete=False)
        print("yade: %-10s p = %6.2f MPa  porosity %.4f  Z %.3f  steps %7d  unbalanced %.1e  dt %.2e s  %.1f s"
              % (label, rec["pressure"] / 1e6, rec["porosity"], rec["coordination"], steps, unb, O.dt,
                 rec["seconds"]), flush=True)
    write_result(sys.argv[2], ids, L, opts, dt0, nu_w, law_check, stages, t0, c0, complete=True)


def write_result(path, ids, L, opts, dt0, nu_w, law_check, stages, t0, c0, complete):
    c1 = resource.getrusage(resource.RUSAGE_SELF)
    result = {
        "complete": complete, "n_spheres": len(ids), "initial_box_side": L,
        "settings": dict(opts, time_step_start=dt0, pwave_time_step=utils.PWaveTimeStep(),
                         wall_poisson_ratio=nu_w, threads=O.numThreads,
                         engines="InsertionSortCollider, Ig2_Sphere_Sphere_ScGeom + Ig2_Box_Sphere_ScGeom, "
                                 "Ip2_FrictMat_FrictMat_MindlinPhys, Law2_ScGeom_MindlinPhys_Mindlin, "
                                 "GlobalStiffnessTimeStepper, TriaxialStressController(stressMask=7), NewtonIntegrator"),
        "contact_law_check_relative_error": law_check,
        "steps": O.iter, "final_dt": O.dt,
        "seconds": {"wall": time.time() - t0, "cpu": (c1.ru_utime - c0.ru_utime) + (c1.ru_stime - c0.ru_stime)},
        "stages": stages,
    }
    with open(path + ".tmp", "w") as f:
        json.dump(result, f, indent=1)
    os.replace(path + ".tmp", path)


try:
    main()
except RuntimeError as e:
    print("yade_dry_compaction.py: error: %s" % e, file=sys.stderr)
    sys.exit(3)
