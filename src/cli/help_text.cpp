#include "help_text.hpp"

#include <memory>

namespace tiltsim::cli {

HelpSection examples(const std::vector<std::string>& command_lines) {
  HelpSection section{command_lines.size() == 1 ? "Example" : "Examples", {}};
  for (const std::string& line : command_lines) section.lines.push_back("$ " + line);
  return section;
}

std::string help_footer(const std::vector<HelpSection>& sections) {
  std::string text;
  for (const HelpSection& section : sections) {
    if (!text.empty()) text += "\n\n";
    // Under a heading the lines are indented by two spaces; without one, a paragraph.
    if (!section.heading.empty()) text += section.heading + ":\n";
    const std::string indent = section.heading.empty() ? "" : "  ";
    for (std::size_t i = 0; i < section.lines.size(); ++i) {
      text += (i == 0 ? "" : "\n") + indent + section.lines[i];
    }
  }
  return text;
}

const CLI::App* command_without_arguments(const CLI::App& app, int argc,
                                          const CLI::ParseError& error) {
  if (dynamic_cast<const CLI::RequiredError*>(&error) == nullptr) return nullptr;
  if (argc == 1) return &app;
  // A subcommand was parsed and argv holds nothing after its name.
  const std::vector<CLI::App*> chosen = app.get_subcommands();
  if (argc == 2 && chosen.size() == 1) return chosen.front();
  return nullptr;
}

std::string no_arguments_help(const CLI::App& app, const CLI::App& command) {
  const bool top = &command == &app;
  const std::string name = top ? app.get_name() : app.get_name() + " " + command.get_name();
  const auto formatter = std::dynamic_pointer_cast<CLI::Formatter>(command.get_formatter());
  if (formatter == nullptr) return command.help(top ? "" : app.get_name());
  std::string text = name + (top ? ": missing a command\n" : ": missing arguments\n");
  text += formatter->make_usage(&command, name);
  if (top) text += formatter->make_subcommands(&command, CLI::AppFormatMode::Normal);
  // Of the footer (sections joined by blank lines, as help_footer() makes it), the examples.
  const std::string footer = command.get_footer();
  for (std::size_t start = 0; start < footer.size();) {
    std::size_t end = footer.find("\n\n", start);
    if (end == std::string::npos) end = footer.size();
    const std::string section = footer.substr(start, end - start);
    if (section.rfind("Example", 0) == 0) text += "\n" + section + "\n";
    start = end + 2;
  }
  text += top ? "\nRun '" + name + " COMMAND --help' for a command's options and examples.\n"
              : "\nRun '" + name + " --help' for every option.\n";
  return text;
}

}  // namespace tiltsim::cli
