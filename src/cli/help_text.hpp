// The parts of tiltsim's help that CLI11 does not make from the options: the sections after the
// option list (notes, exit status, example command lines that work from the source tree), and what
// a command given no arguments at all prints instead of CLI11's one-line "X is required".
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace tiltsim::cli {

// One section of a help footer: "Heading:" at the left margin, then each line indented by two
// spaces (the shape help2man turns into a man page section or subsection); with no heading, a
// paragraph at the left margin.
struct HelpSection {
  std::string heading;
  std::vector<std::string> lines;
};

// The "Example:" (one line) or "Examples:" section, last in every footer: shell command lines, each
// shown as "  $ LINE" (help2man's verbatim examples), that work from the source tree with `tiltsim`
// on PATH (tests/cli/basics_test.sh runs every one).
HelpSection examples(const std::vector<std::string>& command_lines);

// `sections` as a help footer, one blank line between sections, to give to CLI::App::footer().
std::string help_footer(const std::vector<HelpSection>& sections);

// The command that was given nothing at all when parsing failed with `error`: `app` itself for a
// bare `tiltsim`, the subcommand for `tiltsim COMMAND` alone; nullptr for any other usage error
// (those keep CLI11's message). `argc` as given to main().
const CLI::App* command_without_arguments(const CLI::App& app, int argc,
                                          const CLI::ParseError& error);

// What such a command prints on stderr (exit 2) to say what to do next: its usage line, for
// `tiltsim` the list of commands, the examples of its help footer, and where its full help is.
std::string no_arguments_help(const CLI::App& app, const CLI::App& command);

}  // namespace tiltsim::cli
