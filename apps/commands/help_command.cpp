#include "help_command.hpp"

#include <cstdio>
#include <functional>
#include <memory>
#include <string>

#include "vfbeam/core/invalid_input.hpp"

namespace vfbeam::cli {

const CLI::App* find_command(const CLI::App& app, const std::string& name) {
  for (const CLI::App* c : app.get_subcommands({}))
    if (c->get_name() == name) return c;
  return nullptr;
}

std::function<int()> add_help_command(CLI::App& app) {
  CLI::App* help_cmd = app.add_subcommand("help", "Print this help, or a command's: vfbeam help COMMAND");
  auto help_topic = std::make_shared<std::string>();
  help_cmd->add_option("command", *help_topic, "the command to describe")->type_name("COMMAND");
  return [&app, help_topic] {
    if (help_topic->empty()) {
      std::fputs(app.get_formatter()->make_help(&app, "vfbeam", CLI::AppFormatMode::Normal).c_str(), stdout);
      return 0;
    }
    const CLI::App* topic = find_command(app, *help_topic);
    if (!topic) throw InvalidInput("help", "unknown command '" + *help_topic + "'");
    std::fputs(app.get_formatter()->make_help(topic, "vfbeam " + *help_topic, CLI::AppFormatMode::Normal).c_str(),
               stdout);
    return 0;
  };
}

}  // namespace vfbeam::cli
