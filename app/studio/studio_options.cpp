#include "app/studio/studio_options.h"

#include "help/help_text.h"

#include <optional>

namespace yalta::studio {

namespace {

// The value of an option that takes one, from `--opt=VALUE` or the next argument.
std::optional<std::string> takeValue(const std::vector<std::string> &args,
                                     std::size_t &index,
                                     const std::string &inlineValue,
                                     bool hasInlineValue) {
    if (hasInlineValue)
        return inlineValue.empty() ? std::nullopt : std::optional(inlineValue);
    if (index + 1 >= args.size())
        return std::nullopt;
    return args[++index];
}

} // namespace

Result<StudioOptions> parseStudioOptions(const std::vector<std::string> &args) {
    using R = Result<StudioOptions>;
    StudioOptions options;
    bool optionsEnded = false;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string &arg = args[i];
        if (optionsEnded || arg == "-" || arg.empty() || arg[0] != '-') {
            if (!options.file.empty())
                return R::failure("only one FILE can be opened ('" + options.file + "' and '" + arg
                                  + "')");
            if (arg.empty())
                return R::failure("empty FILE name");
            options.file = arg;
            continue;
        }
        if (arg == "--") {
            optionsEnded = true;
            continue;
        }
        const std::size_t equals = arg.find('=');
        const std::string name = arg.substr(0, equals);
        const bool hasInlineValue = equals != std::string::npos;
        const std::string inlineValue = hasInlineValue ? arg.substr(equals + 1) : std::string();

        std::string *target = nullptr;
        if (name == "--world")
            target = &options.world;
        else if (name == "--script")
            target = &options.script;
        else if (name == "--screenshot")
            target = &options.screenshot;
        else if (name == "--replay")
            target = &options.replay;
        if (target) {
            std::optional<std::string> value = takeValue(args, i, inlineValue, hasInlineValue);
            if (!value)
                return R::failure("option '" + name + "' needs a value");
            *target = std::move(*value);
            continue;
        }

        bool *flag = nullptr;
        if (name == "--help" || name == "-h")
            flag = &options.help;
        else if (name == "--version")
            flag = &options.version;
        else if (name == "--run")
            flag = &options.run;
        if (!flag)
            return R::failure("unknown option '" + name + "'");
        if (hasInlineValue)
            return R::failure("option '" + name + "' takes no value");
        *flag = true;
    }
    return R::success(std::move(options));
}

std::string studioUsage() {
    const help::ProgramHelp &studio = help::studioHelpTable();
    std::string usage = help::usageText(studio, studio.commands.front());
    usage.pop_back(); // one line, without its newline
    return usage;
}

std::string studioHelp() {
    return help::programHelpText(help::studioHelpTable());
}

} // namespace yalta::studio
