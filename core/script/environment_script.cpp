#include "script/environment_script.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <sstream>

namespace yalta::script {

namespace {

using exec::SignalKind;

// Reads one script line, character by character, with its column.
class LineReader {
public:
    LineReader(std::string_view text, int line)
        : m_text(text)
        , m_line(line) {}

    void skipBlanks() {
        while (m_at < m_text.size()
               && (m_text[m_at] == ' ' || m_text[m_at] == '\t' || m_text[m_at] == '\r'))
            ++m_at;
    }
    bool atEnd() {
        skipBlanks();
        return m_at >= m_text.size();
    }
    // The column of the next character that is not a blank.
    int column() {
        skipBlanks();
        return static_cast<int>(m_at) + 1;
    }
    char peek() {
        skipBlanks();
        return m_at < m_text.size() ? m_text[m_at] : '\0';
    }
    bool accept(char c) {
        if (peek() != c)
            return false;
        ++m_at;
        return true;
    }
    // A word: letters, digits, _ . - + (a name, a keyword or a number).
    std::string word() {
        skipBlanks();
        std::size_t start = m_at;
        while (m_at < m_text.size()
               && (std::isalnum(static_cast<unsigned char>(m_text[m_at])) || m_text[m_at] == '_'
                   || m_text[m_at] == '.' || m_text[m_at] == '-' || m_text[m_at] == '+'))
            ++m_at;
        return std::string(m_text.substr(start, m_at - start));
    }
    Result<std::string> quoted() {
        int col = column();
        ++m_at; // the opening quote
        std::string value;
        while (m_at < m_text.size() && m_text[m_at] != '"') {
            if (m_text[m_at] == '\\' && m_at + 1 < m_text.size()) {
                char e = m_text[++m_at];
                value += e == 'n' ? '\n' : e == 't' ? '\t' : e;
            } else {
                value += m_text[m_at];
            }
            ++m_at;
        }
        if (m_at >= m_text.size())
            return Result<std::string>::failure(error(col, "unterminated string"));
        ++m_at;
        return Result<std::string>::success(value);
    }
    std::string error(int col, const std::string &message) const {
        return std::to_string(m_line) + ":" + std::to_string(col) + ": " + message;
    }
    int line() const { return m_line; }

private:
    std::string_view m_text;
    int m_line;
    std::size_t m_at = 0;
};

bool parseNumber(const std::string &text, double &out) {
    if (text.empty())
        return false;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
    return ec == std::errc() && end == text.data() + text.size() && std::isfinite(out);
}

std::string normalized(const ScriptArg &arg) {
    double number = 0;
    if (!arg.quoted && parseNumber(arg.text, number))
        return expr::numberText(number);
    return arg.text;
}

// Name(ARG, ...), where ARG is a literal, `*` (patterns) or `$N` (signals to send).
Result<ScriptSignal> readSignal(LineReader &in, bool pattern) {
    ScriptSignal signal;
    signal.line = in.line();
    signal.column = in.column();
    std::string name = in.word();
    std::optional<SignalKind> kind = exec::signalKindFromName(name);
    if (!kind)
        return Result<ScriptSignal>::failure(
            in.error(signal.column, "unknown signal '" + name + "'"));
    if (pattern != exec::isOutput(*kind))
        return Result<ScriptSignal>::failure(in.error(
            signal.column,
            pattern ? "'" + name
                          + "' is an input: a pattern matches an output signal (Qact, Qcond, ...)"
                    : "'" + name
                          + "' is an output: only inputs (Ract, Rcond, Revent, Ralt, Rval) can be "
                            "sent"));
    signal.kind = *kind;
    if (!in.accept('('))
        return Result<ScriptSignal>::failure(in.error(in.column(), "expected '(' after " + name));
    if (in.accept(')'))
        return Result<ScriptSignal>::success(signal);
    for (;;) {
        ScriptArg arg;
        arg.line = in.line();
        arg.column = in.column();
        char c = in.peek();
        if (c == '*' && pattern) {
            in.accept('*');
            arg.kind = ScriptArg::Kind::Any;
        } else if (c == '$' && !pattern) {
            in.accept('$');
            std::string n = in.word();
            if (n.size() != 1 || n[0] < '1' || n[0] > '9')
                return Result<ScriptSignal>::failure(in.error(arg.column, "expected $1 to $9"));
            arg.kind = ScriptArg::Kind::Match;
            arg.match = n[0] - '0';
        } else if (c == '"') {
            Result<std::string> text = in.quoted();
            if (!text)
                return Result<ScriptSignal>::failure(text.error());
            arg.text = text.value();
            arg.quoted = true;
        } else {
            arg.text = in.word();
            if (arg.text.empty())
                return Result<ScriptSignal>::failure(in.error(
                    arg.column, std::string("unexpected '")
                                    + (c ? std::string(1, c) : "end of line") + "' in " + name));
        }
        signal.args.push_back(arg);
        if (in.accept(')'))
            break;
        if (!in.accept(','))
            return Result<ScriptSignal>::failure(
                in.error(in.column(), "expected ',' or ')' in " + name));
    }
    return Result<ScriptSignal>::success(signal);
}

// The shapes of the inputs (semantics.md §2), checked when the script is read.
std::optional<std::string> checkInput(const ScriptSignal &s) {
    auto literal = [&](std::size_t i) {
        return i < s.args.size() && s.args[i].kind == ScriptArg::Kind::Literal;
    };
    std::size_t n = s.args.size();
    switch (s.kind) {
    case SignalKind::Ract:
        if (n < 2 || n > 3)
            return "Ract takes an action, an answer and maybe a reason";
        if (literal(1)) {
            const std::string &w = s.args[1].text;
            if (w != "ok" && w != "nok" && w != "end" && w != "stop" && w != "redo" && w != "back"
                && w != "terminate")
                return "Ract's answer is ok, nok, end, stop, redo, back or terminate, not '" + w
                       + "'";
        }
        return std::nullopt;
    case SignalKind::Rcond:
        if (n != 2)
            return "Rcond takes a condition and ok or nok";
        if (literal(1) && s.args[1].text != "ok" && s.args[1].text != "nok")
            return "Rcond's answer is ok or nok, not '" + s.args[1].text + "'";
        return std::nullopt;
    case SignalKind::Revent:
        if (n != 1)
            return "Revent takes one event";
        return std::nullopt;
    case SignalKind::Rconfirm:
        if (n != 1)
            return "Rconfirm takes one action";
        return std::nullopt;
    case SignalKind::Ralt: {
        if (n != 2)
            return "Ralt takes an alternative and a branch number";
        double b = 0;
        if (literal(1)
            && (!parseNumber(s.args[1].text, b) || b != std::floor(b) || std::fabs(b) > 1e15))
            return "Ralt's branch is an integer, not '" + s.args[1].text + "'";
        return std::nullopt;
    }
    case SignalKind::Rval:
        if (n != 2)
            return "Rval takes a path and a value";
        return std::nullopt;
    default:
        return std::nullopt;
    }
}

Result<ScriptRule> readRule(LineReader &in) {
    ScriptRule rule;
    rule.line = in.line();
    int keywordColumn = in.column();
    std::string keyword = in.word();
    auto fail = [&](int col, const std::string &message) {
        return Result<ScriptRule>::failure(in.error(col, message));
    };
    auto readNumber = [&](const char *what, double &out) -> std::optional<std::string> {
        int col = in.column();
        std::string text = in.word();
        if (!parseNumber(text, out))
            return in.error(col, std::string("expected ") + what + ", found '" + text + "'");
        if (out < 0)
            return in.error(col, std::string(what) + " cannot be negative: " + text);
        return std::nullopt;
    };
    if (keyword == "on") {
        Result<ScriptSignal> pattern = readSignal(in, true);
        if (!pattern)
            return Result<ScriptRule>::failure(pattern.error());
        rule.pattern = pattern.value();
    } else if (keyword == "at") {
        rule.isAt = true;
        if (auto e = readNumber("a time in seconds", rule.delay))
            return Result<ScriptRule>::failure(*e);
    } else {
        return fail(keywordColumn, "expected 'on' or 'at', found '" + keyword + "'");
    }
    int col = in.column();
    std::string next = in.word();
    if (!rule.isAt && next == "after") {
        if (auto e = readNumber("a delay in seconds", rule.delay))
            return Result<ScriptRule>::failure(*e);
        col = in.column();
        next = in.word();
    }
    if (next != "send")
        return fail(col, "expected 'send', found '" + next + "'");
    for (;;) {
        Result<ScriptSignal> signal = readSignal(in, false);
        if (!signal)
            return Result<ScriptRule>::failure(signal.error());
        if (std::optional<std::string> problem = checkInput(signal.value()))
            return fail(signal.value().column, *problem);
        if (rule.isAt)
            for (const ScriptArg &arg : signal.value().args)
                if (arg.kind == ScriptArg::Kind::Match)
                    return fail(arg.column, "$" + std::to_string(arg.match)
                                                + " in an 'at' rule: no output was matched");
        rule.send.push_back(signal.value());
        if (!in.accept(','))
            break;
    }
    if (in.atEnd())
        return Result<ScriptRule>::success(rule);
    col = in.column();
    next = in.word();
    if (next != "times" || rule.isAt)
        return fail(col, "unexpected '" + next + "' at the end of the rule");
    double times = 0;
    col = in.column();
    if (auto e = readNumber("a count", times))
        return Result<ScriptRule>::failure(*e);
    if (times < 1 || times != std::floor(times))
        return fail(col, "times needs a count of at least 1");
    if (times > 1e9)
        return fail(col, "times is at most 1000000000");
    rule.times = static_cast<int>(times);
    if (!in.atEnd())
        return fail(in.column(), "unexpected text after the rule");
    return Result<ScriptRule>::success(rule);
}

} // namespace

std::string textHash(const std::string &text) {
    std::uint64_t hash = 0xcbf29ce484222325ull;
    for (unsigned char c : text) {
        hash ^= c;
        hash *= 0x100000001b3ull;
    }
    char digits[17];
    std::snprintf(digits, sizeof digits, "%016llx", static_cast<unsigned long long>(hash));
    return digits;
}

Result<EnvironmentScript> parseEnvironmentScript(const std::string &text) {
    EnvironmentScript script;
    script.hash = textHash(text);
    std::istringstream lines(text);
    std::string line;
    for (int number = 1; std::getline(lines, line); ++number) {
        // A comment runs from '#' outside a string to the end of the line.
        bool inString = false;
        for (std::size_t i = 0; i < line.size(); ++i) {
            if (line[i] == '"' && (i == 0 || line[i - 1] != '\\'))
                inString = !inString;
            if (line[i] == '#' && !inString) {
                line.resize(i);
                break;
            }
        }
        LineReader in(line, number);
        if (in.atEnd())
            continue;
        Result<ScriptRule> rule = readRule(in);
        if (!rule)
            return Result<EnvironmentScript>::failure(rule.error());
        script.rules.push_back(rule.value());
    }
    return Result<EnvironmentScript>::success(script);
}

bool matches(const ScriptSignal &pattern, const exec::Signal &output) {
    return pattern.kind == output.kind && matches(pattern, exec::argumentTexts(output));
}

bool matches(const ScriptSignal &pattern, const std::vector<std::string> &args) {
    if (pattern.args.size() > args.size())
        return false;
    for (std::size_t i = 0; i < pattern.args.size(); ++i) {
        const ScriptArg &p = pattern.args[i];
        if (p.kind == ScriptArg::Kind::Any || p.text == args[i])
            continue; // the same text is the same number too
        std::string expected = normalized(p);
        double a = 0, b = 0;
        bool numbers = parseNumber(expected, a) && parseNumber(args[i], b);
        if (numbers ? a != b : expected != args[i])
            return false;
    }
    return true;
}

Result<exec::Signal> instantiate(const ScriptSignal &signal, const exec::Signal &matched) {
    return instantiate(signal, matched, exec::argumentTexts(matched));
}

Result<exec::Signal> instantiate(const ScriptSignal &signal,
                                 const exec::Signal &matched,
                                 const std::vector<std::string> &given) {
    for (const ScriptArg &arg : signal.args)
        if (arg.kind == ScriptArg::Kind::Match && arg.match > static_cast<int>(given.size()))
            return Result<exec::Signal>::failure(
                std::to_string(arg.line) + ":" + std::to_string(arg.column) + ": $"
                + std::to_string(arg.match) + " is past the last argument of "
                + exec::toText(matched) + " (it has " + std::to_string(given.size()) + ")");
    // Each argument as text, read where it is: a literal's own, or the output's $n.
    const std::size_t count = signal.args.size();
    auto text = [&signal, &given](std::size_t i) -> const std::string & {
        const ScriptArg &arg = signal.args[i];
        return arg.kind == ScriptArg::Kind::Match ? given[static_cast<std::size_t>(arg.match - 1)]
                                                  : arg.text;
    };
    exec::Signal s;
    s.kind = signal.kind;
    if (count > 0)
        s.subject = text(0);
    switch (signal.kind) {
    case SignalKind::Ract:
        s.word = text(1);
        if (count > 2)
            s.reason = text(2);
        break;
    case SignalKind::Rcond:
        s.word = text(1);
        break;
    case SignalKind::Ralt: {
        double b = 0;
        if (!parseNumber(text(1), b) || b != std::floor(b) || std::fabs(b) > 1e15)
            return Result<exec::Signal>::failure(
                std::to_string(signal.line) + ":" + std::to_string(signal.column)
                + ": Ralt's branch is an integer, not '" + text(1) + "'");
        s.branch = static_cast<long long>(b);
        break;
    }
    case SignalKind::Rval: {
        const ScriptArg &v = signal.args[1];
        const std::string &given1 = text(1);
        double n = 0;
        if (v.kind == ScriptArg::Kind::Literal && v.quoted)
            s.value = given1;
        else if (given1 == "true" || given1 == "false")
            s.value = given1 == "true";
        else if (parseNumber(given1, n))
            s.value = n;
        else
            s.value = given1;
        break;
    }
    default:
        break;
    }
    return Result<exec::Signal>::success(std::move(s));
}

} // namespace yalta::script
