#include "slopenav/cli/options.hpp"

namespace slopenav::cli {

CLI::Option* addParsedOption(CLI::App& cmd, const std::string& name, const std::string& description,
                             const std::string& type_name, const std::string& shown_default,
                             std::function<void(const std::string&)> assign) {
  CLI::Option* option = cmd.add_option_function<std::string>(
      name,
      [name, assign = std::move(assign)](const std::string& text) {
        try {
          assign(text);
        } catch (const std::invalid_argument& e) {
          throw CLI::ValidationError(name, e.what());
        }
      },
      description);
  option->type_name(type_name);
  if (!shown_default.empty()) option->default_str(shown_default);
  return option;
}

}  // namespace slopenav::cli
