// The `vnect` command-line tool: maps a subcommand name to its Run function (see cmd_*.cc).
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <glog/logging.h>

#include "command_registry.h"

namespace vnect::app {

std::map<std::string, Command>& CommandRegistry() {
  static std::map<std::string, Command> registry;
  return registry;
}

namespace {

void PrintUsage(FILE* out) {
  std::fprintf(out, "usage: vnect <command> [options]\n\ncommands:\n");
  for (const auto& [name, command] : CommandRegistry()) {
    std::fprintf(out, "  %-10s %s\n", name.c_str(), command.summary.c_str());
  }
  std::fprintf(out, "\n`vnect <command> --help` describes a command's options.\n");
}

}  // namespace
}  // namespace vnect::app

int main(int argc, char** argv) {
  google::InitGoogleLogging(argv[0]);
  FLAGS_logtostderr = true;
  using vnect::app::CommandRegistry;
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
    vnect::app::PrintUsage(argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  auto it = CommandRegistry().find(argv[1]);
  if (it == CommandRegistry().end()) {
    std::fprintf(stderr, "vnect: unknown command '%s'\n\n", argv[1]);
    vnect::app::PrintUsage(stderr);
    return 2;
  }
  // The subcommand sees "vnect <name>" as its program name and only its own arguments.
  std::string program = std::string("vnect ") + argv[1];
  std::vector<char*> sub_argv = {program.data()};
  for (int i = 2; i < argc; ++i) sub_argv.push_back(argv[i]);
  return it->second.run(static_cast<int>(sub_argv.size()), sub_argv.data());
}
