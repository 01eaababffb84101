#include "exec/plan_diff.h"

#include "lang/printer.h"

namespace yalta::exec {

namespace {

bool sameGuards(const lang::Node &a, const lang::Node &b) {
    if (a.guards.size() != b.guards.size())
        return false;
    for (std::size_t i = 0; i < a.guards.size(); ++i)
        if (a.guards[i].condition.text != b.guards[i].condition.text)
            return false;
    return true;
}

// The node itself, its children aside.
bool sameHead(const lang::Node &a, const lang::Node &b) {
    return a.kind == b.kind && a.actType == b.actType && a.name.text == b.name.text
           && sameGuards(a, b) && a.children.size() == b.children.size();
}

bool sameTerm(const lang::Node &a, const lang::Node &b) {
    if (!sameHead(a, b))
        return false;
    for (std::size_t i = 0; i < a.children.size(); ++i)
        if (!sameTerm(a.children[i], b.children[i]))
            return false;
    return true;
}

// The declarations as text, the plan's term left out.
std::string declarationsOf(lang::Program program) {
    program.plan->body = lang::Node::seq();
    program.plan->body.comments = {};
    program.checkpoint.reset();
    return lang::print(program);
}

} // namespace

Result<std::optional<PlanEdit>> planEditBetween(const lang::Program &running,
                                                const lang::Program &edited) {
    using Answer = Result<std::optional<PlanEdit>>;
    if (!running.plan || !edited.plan)
        return Answer::failure("a plan is missing");
    if (declarationsOf(running) != declarationsOf(edited))
        return Answer::failure("the declarations changed: an online edit changes the plan's "
                               "term only (declare instances and classes before running)");
    const lang::Node *from = &running.plan->body;
    const lang::Node *to = &edited.plan->body;
    if (sameTerm(*from, *to))
        return Answer::success(std::nullopt);
    // Down while a single child holds every difference.
    for (;;) {
        if (!sameHead(*from, *to))
            break;
        const lang::Node *differing = nullptr;
        std::size_t count = 0;
        for (std::size_t i = 0; i < from->children.size(); ++i)
            if (!sameTerm(from->children[i], to->children[i])) {
                differing = &from->children[i];
                ++count;
            }
        if (count != 1)
            break;
        const std::size_t index = static_cast<std::size_t>(differing - from->children.data());
        from = differing;
        to = &to->children[index];
    }
    return Answer::success(PlanEdit{from->id, *to});
}

} // namespace yalta::exec
