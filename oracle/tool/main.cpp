// celldda-oracle: the exact CGAL/GMP reference for the celldda traversal, as a command.
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "trace_command.hpp"
#include "trace_options.hpp"

namespace {

const char* const tool_usage =
    "usage: celldda-oracle <command> [options]\n"
    "\n"
    "The exact reference traversal of docs/contract.md, in rational arithmetic.\n"
    "\n"
    "commands:\n"
    "  trace    trace ray lines exactly (celldda-oracle trace --help)\n"
    "\n"
    "options:\n"
    "  --help   print this help\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace celldda::oracle_tool;
  if (argc >= 2 && std::strcmp(argv[1], "--help") == 0) {
    std::fputs(tool_usage, stdout);
    return 0;
  }
  if (argc < 2 || std::strcmp(argv[1], "trace") != 0) {
    if (argc >= 2) std::fprintf(stderr, "celldda-oracle: unknown command '%s'\n", argv[1]);
    std::fputs(tool_usage, stderr);
    return 2;
  }
  TraceOptions options;
  std::string error;
  switch (parse_trace_options(std::vector<std::string>(argv + 2, argv + argc), options, error)) {
    case ParseResult::help: std::fputs(trace_usage, stdout); return 0;
    case ParseResult::bad:
      std::fprintf(stderr, "celldda-oracle trace: %s\n%s", error.c_str(), trace_usage);
      return 2;
    case ParseResult::run: break;
  }
  return run_trace(options);
}
