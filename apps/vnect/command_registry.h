#pragma once

#include <functional>
#include <map>
#include <string>

namespace vnect::app {

// A subcommand: `vnect NAME args...` calls run(argc, argv) with argv[0] = "vnect NAME".
// It returns the process exit code: 0 on success, non-zero (with a message on stderr) on failure.
struct Command {
  std::string summary;  // One line for `vnect --help`.
  std::function<int(int argc, char** argv)> run;
};

// Every cmd_*.cc registers its subcommand at static-initialisation time, so adding a command means
// adding one file and nothing else.
std::map<std::string, Command>& CommandRegistry();

struct RegisterCommand {
  RegisterCommand(const std::string& name, const std::string& summary,
                  std::function<int(int, char**)> run) {
    CommandRegistry()[name] = Command{summary, std::move(run)};
  }
};

}  // namespace vnect::app

#define VNECT_REGISTER_COMMAND(name, summary, fn) \
  static const ::vnect::app::RegisterCommand vnect_register_##fn(name, summary, fn)
