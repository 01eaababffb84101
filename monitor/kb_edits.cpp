#include "monitor/kb_edits.h"

#include "control/controller.h"
#include "kb/value_text.h"

namespace yalta::monitor {

KbEdits::KbEdits(control::Controller &controller,
                 kb::KnowledgeBase &kb,
                 const lang::Program &program,
                 QObject *parent)
    : QObject(parent)
    , m_controller(controller)
    , m_kb(kb)
    , m_program(program) {}

// The controller logs it and the rules see it.
Status KbEdits::logged(const std::string &what) {
    m_controller.operatorEdited(what);
    emit stateChanged(); // a rule may have asked for something: the run can move again
    return succeeded();
}

Status KbEdits::defineClass(const std::string &name, const std::string &parent) {
    m_kb.setTime(m_controller.time());
    Status made = m_kb.defineClass(name, parent, {});
    if (!made)
        return made;
    return logged("class " + name + (parent.empty() ? std::string() : " : " + parent));
}

Status KbEdits::createInstance(const std::string &name,
                               const std::string &className,
                               const std::string &container) {
    m_kb.setTime(m_controller.time());
    if (!container.empty() && !m_kb.findObject(container))
        return Status::failure("unknown container '" + container + "'");
    Status made = m_kb.createObject(name, className, {});
    if (!made)
        return made;
    if (!container.empty()) {
        Status placed = m_kb.setContainer(name, container);
        if (!placed) {
            m_kb.destroyObject(name); // refused whole
            return placed;
        }
    }
    return logged("instance " + name + " : " + className
                  + (container.empty() ? std::string() : " in " + container));
}

Status KbEdits::setValueText(const std::string &path, const std::string &text) {
    m_kb.setTime(m_controller.time());
    if (m_kb.isSensor(path))
        return Status::failure("*" + path + " is a sensor: the world computes it");
    Result<expr::Value> value = kb::parseValueText(text, m_kb);
    if (!value)
        return Status::failure(value.error());
    // Typed: the world and the rules read a path as the type it has (a position a vector).
    std::optional<expr::Value> before = m_kb.read(path);
    if (before && !std::holds_alternative<std::monostate>(*before)
        && before->index() != value.value().index())
        return Status::failure("*" + path + " holds " + expr::typeName(*before) + ", not "
                               + expr::typeName(value.value()));
    Status set = m_kb.setValue(path, value.value());
    if (!set)
        return set;
    return logged("set " + path + " = " + expr::valueText(value.value()));
}

Result<kb::Fact> KbEdits::declaredFact(const std::string &text) const {
    Result<kb::Fact> fact = kb::parseFactText(text, m_kb);
    if (!fact)
        return fact;
    const kb::Fact &f = fact.value();
    for (const lang::RelationDecl &r : m_program.relations) {
        if (r.name.text != f.relation)
            continue;
        if (r.arity != static_cast<int>(f.args.size()))
            return Result<kb::Fact>::failure("relation " + f.relation + " takes "
                                             + std::to_string(r.arity) + " arguments, not "
                                             + std::to_string(f.args.size()));
        return fact;
    }
    return Result<kb::Fact>::failure("the plan declares no relation '" + f.relation + "'");
}

Status KbEdits::addFactText(const std::string &text) {
    m_kb.setTime(m_controller.time());
    Result<kb::Fact> fact = declaredFact(text);
    if (!fact)
        return Status::failure(fact.error());
    if (m_kb.hasFact(fact.value()))
        return Status::failure(kb::factText(fact.value()) + " already holds");
    Status added = m_kb.addFact(fact.value());
    if (!added)
        return added;
    return logged("add " + kb::factText(fact.value()));
}

Status KbEdits::removeFactText(const std::string &text) {
    m_kb.setTime(m_controller.time());
    Result<kb::Fact> fact = declaredFact(text);
    if (!fact)
        return Status::failure(fact.error());
    if (!m_kb.hasFact(fact.value()))
        return Status::failure(kb::factText(fact.value()) + " does not hold");
    Status removed = m_kb.delFact(fact.value());
    if (!removed)
        return removed;
    return logged("del " + kb::factText(fact.value()));
}

Result<std::vector<std::string>>
KbEdits::addStock(const std::string &stock, const std::string &className, int count) {
    using Made = Result<std::vector<std::string>>;
    m_kb.setTime(m_controller.time());
    if (!m_kb.findObject(stock))
        return Made::failure("unknown stock '" + stock + "'");
    if (!m_kb.findClass(className))
        return Made::failure("unknown class '" + className + "'");
    if (count < 1)
        return Made::failure("add at least one item to the stock");
    std::optional<expr::Value> at = m_kb.read(stock + ".position");
    kb::Attributes values;
    if (at && std::holds_alternative<expr::Vec3>(*at))
        values["position"] = *at;
    std::vector<std::string> names;
    for (int k = 1; static_cast<int>(names.size()) < count; ++k) {
        const std::string name = className + "_" + std::to_string(k);
        if (m_kb.findObject(name))
            continue;
        Status made = m_kb.createObject(name, className, values);
        if (made)
            made = m_kb.setContainer(name, stock);
        if (!made) {
            for (const std::string &n : names)
                m_kb.destroyObject(n);
            return Made::failure(made.error());
        }
        names.push_back(name);
    }
    std::string what = "stock " + stock + " +" + std::to_string(count) + " " + className + ":";
    for (const std::string &n : names)
        what += " " + n;
    logged(what);
    return Made::success(std::move(names));
}

} // namespace yalta::monitor
