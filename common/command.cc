#include "command.h"

#include "blas_threads.h"
#include "input_error.h"
#include "parameters.h"
#include "resume.h"
#include "run_directory.h"
#include "text.h"

#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <new>
#include <sstream>
#include <iostream>

namespace pscreep
{
  namespace
  {
    /// The libraries this process runs on, for `--version`: deal.II, the BLAS (its speed sets
    /// the supernodal Cholesky's, docs/building.md) and MPI.
    void print_libraries(std::ostream &out)
    {
      out << "  deal.II " << DEAL_II_PACKAGE_VERSION << "\n";
      const std::string blas = blas_configuration();
      out << "  BLAS: "
          << (blas.empty() ? "not OpenBLAS (if it is Debian's reference BLAS, the aggregate model's large solves take "
                             "about 3x as long: scripts/install_dependencies.sh installs OpenBLAS)"
                           : blas)
          << "\n";
      char mpi[MPI_MAX_LIBRARY_VERSION_STRING];
      int length = 0;
      if (MPI_Get_library_version(mpi, &length) == MPI_SUCCESS)  // allowed before MPI_Init
        {
          std::string first_line(mpi, length);
          out << "  MPI: " << first_line.substr(0, first_line.find_first_of("\n,")) << "\n";
        }
    }

    void usage(std::ostream &out, const std::vector<std::unique_ptr<Command>> &commands)
    {
      out << "pscreep " << code_version() << ": pressure-solution creep, one contact to an aggregate\n\n"
          << "usage: pscreep <command> [<input.prm>] [--set \"Section/Name=value\"]... [--output DIR]\n"
          << "       (contact, aggregate: --resume DIR; analyze, study: --skip-damaged;\n"
          << "        every command: --overwrite, to replace another run in DIR)\n"
          << "       pscreep <command> --help     (every parameter with default, range and [unit])\n"
          << "       pscreep --version\n\n"
          << "commands:\n";
      for (const auto &c : commands)
        out << "  " << c->name() << std::string(12 - std::min<std::size_t>(11, c->name().size()), ' ') << c->summary()
            << "\n";
    }

    // Every parameter as "Section/Name = default  [unit] documentation  (allowed: pattern)",
    // read back from deal.II's JSON description of the declared tree.
    void print_help_tree(std::ostream &out, const nlohmann::json &node, const std::string &path)
    {
      for (auto it = node.begin(); it != node.end(); ++it)
        {
          const nlohmann::json &v = it.value();
          const std::string name = path.empty() ? it.key() : path + "/" + it.key();
          if (v.is_object() && v.contains("default_value"))
            {
              out << "  " << name << " = " << v["default_value"].get<std::string>() << "\n"
                  << "      " << v.value("documentation", std::string()) << "\n"
                  << "      allowed: " << v.value("pattern_description", std::string()) << "\n";
            }
          else if (v.is_object()) print_help_tree(out, v, name);
        }
    }

    void print_help(std::ostream &out, const dealii::ParameterHandler &prm)
    {
      std::ostringstream json;
      prm.print_parameters(json, dealii::ParameterHandler::OutputStyle::JSON);
      print_help_tree(out, nlohmann::json::parse(json.str()), "");
    }

    // One printable line: control bytes and broken UTF-8 shown as '?', at most 500 bytes.
    std::string one_printable_line(const std::string &message)
    {
      std::string out;
      for (std::size_t i = 0; i < message.size() && out.size() < 500;)
        {
          const unsigned char c = message[i];
          std::size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xe ? 3 : (c >> 3) == 0x1e ? 4 : 0;
          bool valid = n > 0 && i + n <= message.size();
          for (std::size_t k = 1; valid && k < n; ++k) valid = (static_cast<unsigned char>(message[i + k]) >> 6) == 0x2;
          if (!valid) n = 1;
          if (c == '\n' || c == '\t' || c == '\r') out += ' ';
          else if (!valid || c < 0x20 || c == 0x7f) out += '?';
          else out += message.substr(i, n);
          i += n;
        }
      if (out.size() >= 500) out += "...";
      return out;
    }

    // deal.II's what() carries a stack trace; its print_info() is the message itself.
    std::string dealii_message(const dealii::ExceptionBase &e)
    {
      std::ostringstream s;
      e.print_info(s);
      return e.get_exc_name() + std::string(": ") + s.str();
    }

    // The parameter text goes into an HDF5 attribute (at most 64 KiB in an object header).
    void check_parameters_size(const dealii::ParameterHandler &prm, const std::string &command)
    {
      const std::size_t limit = 60000, size = parameters_text(prm, command).size();
      if (size <= limit) return;
      std::ostringstream json;
      prm.print_parameters(json, dealii::ParameterHandler::OutputStyle::ShortJSON);
      std::string longest;
      std::size_t longest_size = 0;
      std::function<void(const nlohmann::json &, const std::string &)> walk = [&](const nlohmann::json &n,
                                                                                  const std::string &path) {
        for (auto it = n.begin(); it != n.end(); ++it)
          {
            const std::string name = path.empty() ? it.key() : path + "/" + it.key();
            if (it.value().is_string() && it.value().get<std::string>().size() > longest_size)
              longest = name, longest_size = it.value().get<std::string>().size();
            else if (it.value().is_object()) walk(it.value(), name);
          }
      };
      walk(nlohmann::json::parse(json.str()), "");
      throw InputError("the parameters take " + std::to_string(size) + " bytes, more than the " +
                       std::to_string(limit) + " that results.h5 can store; the longest is '" + longest + "' (" +
                       std::to_string(longest_size) + " bytes)");
    }

    Command *find_command(const std::string &name, const std::vector<std::unique_ptr<Command>> &commands)
    {
      for (const auto &c : commands)
        if (c->name() == name) return c.get();
      return nullptr;
    }

    // The options after the command name; `help` is set by --help.
    CommandOptions parse_options(const std::vector<std::string> &args, const Command &command, bool &help)
    {
      CommandOptions options;
      help = false;
      for (std::size_t i = 1; i < args.size(); ++i)
        {
          const std::string &a = args[i];
          auto value = [&](const std::string &flag) {
            if (i + 1 >= args.size()) throw InputError(flag + " needs a value");
            return args[++i];
          };
          if (a == "--help" || a == "-h") help = true;
          else if (a == "--set") options.overrides.push_back(value(a));
          else if (a == "--output" || a == "-o")
            {
              options.output_directory = value(a);
              if (options.output_directory.empty()) throw InputError(a + " needs a directory name (got \"\")");
            }
          else if (a == "--resume" && command.supports_resume()) options.resume_directory = value(a);
          else if (a == "--skip-damaged" && command.can_skip_damaged()) options.skip_damaged = true;
          else if (a == "--overwrite") options.overwrite = true;
          else if (!a.empty() && a[0] == '-') throw InputError("unknown option '" + a + "'");
          else if (options.input_file.empty()) options.input_file = a;
          else throw InputError("more than one input file given ('" + options.input_file + "', '" + a + "')");
        }
      return options;
    }

    // Under mpirun with several ranks only the parallel commands may run.
    void require_parallel_command(const Command &command, const std::vector<std::unique_ptr<Command>> &commands)
    {
      if (!dealii::Utilities::MPI::job_supports_mpi() || dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) <= 1 ||
          command.runs_in_parallel())
        return;
      std::string parallel;
      for (const auto &c : commands)
        if (c->runs_in_parallel()) parallel += (parallel.empty() ? "'" : ", '") + c->name() + "'";
      throw InputError("'pscreep " + command.name() + "' runs on one MPI rank only (in parallel: " + parallel + ")");
    }

    void print_command_help(const Command &command, const dealii::ParameterHandler &prm)
    {
      std::cout << "pscreep " << command.name() << ": " << command.summary() << "\n"
                << "Each parameter: Section/Name = default, then [unit] documentation and the allowed values.\n"
                << "Set them in a .prm file (subsection Section / set Name = value / end) or with --set "
                   "\"Section/Name=value\".\n\n";
      print_help(std::cout, prm);
    }

    // Where the parameters come from and where the outputs go: the run directory a command
    // reads, the resumed directory, or output-<input name>.
    void resolve_files(CommandOptions &options, const Command &command)
    {
      if (command.takes_run_directory())
        {
          if (options.input_file.empty() || !std::filesystem::is_directory(options.input_file))
            throw InputError("'pscreep " + command.name() + "' takes a run directory, e.g. 'pscreep " + command.name() +
                             " output-calibration_quartz' ('" + options.input_file + "' is not a directory)");
          options.run_directory = options.input_file;
          options.input_file = command.reads_run_parameters()
                                 ? (std::filesystem::path(options.run_directory) / "parameters.prm").string()
                                 : "";
          if (options.output_directory.empty())
            options.output_directory = (std::filesystem::path(options.run_directory) / command.name()).string();
        }
      if (options.input_file.empty() && options.resume_directory.empty() && options.run_directory.empty())
        throw InputError("no input file given (run 'pscreep " + command.name() + " --help' for the parameters)");
      if (!options.resume_directory.empty() && options.input_file.empty())
        options.input_file = (std::filesystem::path(options.resume_directory) / "parameters.prm").string();
    }

    void choose_output_directory(CommandOptions &options)
    {
      if (options.output_directory.empty())
        options.output_directory = !options.resume_directory.empty()
                                     ? options.resume_directory
                                     : "output-" + std::filesystem::path(options.input_file).stem().string();
    }

    // --resume continues DIR with its own parameters.prm: --set only for the command's
    // continuations, each recorded (with the checkpoint's step) in the lines the run adds to
    // parameters.prm. Returns false if the run there finished and nothing continues it.
    bool read_resume_parameters(const Command &command, dealii::ParameterHandler &prm, CommandOptions &options)
    {
      namespace fs = std::filesystem;
      const fs::path dir(options.resume_directory);
      read_parameters(prm, options.input_file, {});
      const std::vector<std::string> allowed = command.resume_continuations();
      std::string allowed_text;
      for (const std::string &a : allowed) allowed_text += (allowed_text.empty() ? "'" : ", '") + a + "'";
      std::vector<std::pair<std::string, std::string>> before;
      for (const std::string &o : options.overrides)
        {
          const std::string path = override_path(o);
          if (std::find(allowed.begin(), allowed.end(), path) == allowed.end())
            throw InputError("--resume continues the run in '" + dir.string() + "' with its own parameters: '" + path +
                             "' cannot change (a resume may set " +
                             (allowed_text.empty() ? std::string("nothing") : allowed_text) +
                             "); start a new run with --output");
          before.emplace_back(path, get_entry(prm, path));
        }
      read_parameters(prm, "", options.overrides);
      std::string changes;
      for (const auto &[path, old_value] : before)
        {
          const std::string value = get_entry(prm, path);
          if (value != old_value)
            changes += (changes.empty() ? "" : "; ") + path + " = " + value + " (was " + old_value + ")";
        }
      for (const std::string &line : split_list(read_text_file(options.input_file), '\n'))
        if (line.rfind("# Resumed", 0) == 0) options.resume_notes.push_back(line);
      if (fs::exists(dir / "summary.json") && changes.empty())
        {
          if (!dealii::Utilities::MPI::job_supports_mpi() ||
              dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
            std::cerr << "pscreep " << command.name() << ": the run in '" << dir.string()
                      << "' has finished (summary.json); nothing to resume"
                      << (allowed_text.empty() ? std::string() : " (a resume may set " + allowed_text + ")") << "\n";
          return false;
        }
      const std::string step = checkpoint_step((dir / "checkpoint.h5").string());
      options.resume_notes.push_back("# Resumed " + utc_timestamp() + (step.empty() ? "" : " at step " + step) +
                                     (changes.empty() ? "" : ": " + changes));
      return true;
    }

    // Declares, reads and runs: the steps of one command line after the command's name.
    int parse_and_run(Command &command, const std::vector<std::string> &args,
                      const std::vector<std::unique_ptr<Command>> &commands)
    {
      bool help = false;
      CommandOptions options = parse_options(args, command, help);
      require_parallel_command(command, commands);
      dealii::ParameterHandler prm;
      command.declare_parameters(prm);
      if (help)
        {
          print_command_help(command, prm);
          return 0;
        }
      if (!options.resume_directory.empty() && !options.input_file.empty())
        throw InputError("--resume continues '" + options.resume_directory +
                         "' with its own parameters.prm: give no input file ('" + options.input_file + "')");
      resolve_files(options, command);
      if (options.resume_directory.empty()) read_parameters(prm, options.input_file, options.overrides);
      else if (!read_resume_parameters(command, prm, options)) return 0;
      check_parameters_size(prm, command.name());
      choose_output_directory(options);
      const int status = command.run(prm, options);
      keep_run_directory_changes(status == 0 ? RunEnd::finished : RunEnd::failed);
      return status;
    }
  }  // namespace

  RunClaim run_claim(const dealii::ParameterHandler &prm, const CommandOptions &options,
                     const std::vector<std::string> &kept)
  {
    std::ostringstream json;
    prm.print_parameters(json, dealii::ParameterHandler::OutputStyle::ShortJSON);
    RunClaim claim;
    claim.parameters = nlohmann::json::parse(json.str());
    claim.resume = !options.resume_directory.empty();
    claim.overwrite = options.overwrite;
    claim.kept = kept;
    claim.kept.insert(claim.kept.end(), options.caller_files.begin(), options.caller_files.end());
    return claim;
  }

  bool needs_mpi(int argc, char **argv, const std::vector<std::unique_ptr<Command>> &commands)
  {
    // Open MPI, MPICH/Hydra, PMIx and Slurm's PMI each set one of these in every rank.
    for (const char *v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS", "PMI_RANK"})
      if (std::getenv(v)) return true;
    const Command *command = argc < 2 ? nullptr : find_command(argv[1], commands);
    return command && command->starts_mpi();
  }

  int pscreep_main(int argc, char **argv, const std::vector<std::unique_ptr<Command>> &commands)
  {
    // deal.II would print a long stack trace for a failed Assert; ours are reported as one line.
    dealii::deal_II_exceptions::disable_abort_on_exception();
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty() || args[0] == "--help" || args[0] == "-h")
      {
        usage(args.empty() ? std::cerr : std::cout, commands);
        return args.empty() ? 2 : 0;
      }
    if (args[0] == "--version")
      {
        std::cout << "pscreep " << code_version() << "\n";
        print_libraries(std::cout);
        return 0;
      }
    Command *command = find_command(args[0], commands);
    auto fail = [&](int status, const std::string &message) {
      std::cerr << "pscreep " << command->name() << ": error: " << one_printable_line(message) << "\n";
      return status;
    };
    if (!command)
      {
        std::cerr << "pscreep: error: unknown command '" << one_printable_line(args[0]) << "'\n";
        usage(std::cerr, commands);
        return 2;
      }

    try
      {
        return parse_and_run(*command, args, commands);
      }
    catch (const InputError &e)
      {
        undo_run_directory_changes();
        // Bad input is found alike on every MPI rank: one line, from rank 0.
        if (dealii::Utilities::MPI::job_supports_mpi() && dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) > 0)
          return 2;
        return fail(2, e.what());
      }
    catch (const ConvergenceError &e)
      {
        keep_run_directory_changes(RunEnd::failed);
        return fail(3, std::string("solver did not converge: ") + e.what());
      }
    catch (const dealii::ExceptionBase &e)
      {
        keep_run_directory_changes(RunEnd::failed);
        return fail(4, dealii_message(e));
      }
    catch (const std::bad_alloc &)
      {
        keep_run_directory_changes(RunEnd::failed);
        return fail(4, "out of memory (std::bad_alloc): reduce the problem size");
      }
    catch (const std::exception &e)
      {
        keep_run_directory_changes(RunEnd::failed);
        return fail(4, e.what());
      }
  }
}  // namespace pscreep
