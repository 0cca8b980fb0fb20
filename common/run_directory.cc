#include "run_directory.h"

#include "input_error.h"

#include <deal.II/base/parameter_handler.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#ifndef PSCREEP_VERSION
#  define PSCREEP_VERSION "unknown"
#endif

namespace pscreep
{
  namespace fs = std::filesystem;

  void atomic_write_text(const std::string &path, const std::string &content)
  {
    const std::string tmp = path + ".tmp";
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      if (!out) throw std::runtime_error("cannot write '" + tmp + "'");
      out << content;
      out.flush();
      if (!out) throw std::runtime_error("error while writing '" + tmp + "' (disk full?)");
    }
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) throw std::runtime_error("cannot rename '" + tmp + "' to '" + path + "': " + ec.message());
  }

  std::string code_version() { return PSCREEP_VERSION; }

  std::string utc_timestamp()
  {
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    return buf;
  }

  RunDirectory::RunDirectory(const std::string &directory, const std::string &command)
    : directory_(directory), command_(command)
  {
    std::error_code ec;
    fs::create_directories(directory_, ec);
    if (ec || !fs::is_directory(directory_))
      throw InputError("cannot create output directory '" + directory_ + "'" +
                       (ec ? ": " + ec.message() : std::string()));
    const std::string probe = file(".write_test");
    {
      std::ofstream out(probe);
      if (!out) throw InputError("output directory '" + directory_ + "' is not writable");
    }
    fs::remove(probe, ec);
  }

  std::string RunDirectory::file(const std::string &name) const
  {
    return (fs::path(directory_) / name).string();
  }

  void RunDirectory::write_parameters(const dealii::ParameterHandler &prm) const
  {
    std::ostringstream s;
    s << "# Parameters of pscreep " << command_ << ", " << code_version() << ", "
      << utc_timestamp() << "\n";
    prm.print_parameters(s, dealii::ParameterHandler::OutputStyle::PRM);
    const_cast<RunDirectory *>(this)->parameters_text_ = s.str();
    atomic_write_text(file("parameters.prm"), s.str());
  }

  void RunDirectory::write_summary(nlohmann::json summary) const
  {
    summary["command"] = command_;
    summary["code_version"] = code_version();
    summary["finished_utc"] = utc_timestamp();
    atomic_write_text(file("summary.json"), summary.dump(2) + "\n");
  }

  void RunDirectory::write_results(const std::function<void(HDF5File &)> &fill,
                                   const std::string &name) const
  {
    const std::string path = file(name), tmp = path + ".tmp";
    {
      HDF5File h5(tmp, HDF5File::Mode::create);
      h5.write_attribute("/", "code_version", code_version());
      h5.write_attribute("/", "command", command_);
      h5.write_attribute("/", "created_utc", utc_timestamp());
      if (!parameters_text_.empty()) h5.write_attribute("/", "parameters", parameters_text_);
      fill(h5);
    }
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) throw std::runtime_error("cannot rename '" + tmp + "' to '" + path + "': " + ec.message());
  }
}  // namespace pscreep
