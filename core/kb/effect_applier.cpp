#include "kb/effect_applier.h"

namespace yalta::kb {

namespace {

Result<Fact>
evaluateFact(const lang::Expr &call, const ActionScope &scope, const KnowledgeBase &kb) {
    Fact fact{call.text, {}};
    for (const lang::Expr &arg : call.args) {
        Result<expr::Value> v = scope.evaluate(arg, kb);
        if (!v)
            return Result<Fact>::failure(v.error());
        fact.args.push_back(std::move(v).value());
    }
    return Result<Fact>::success(std::move(fact));
}

Status applyKbEffect(const lang::Effect &effect, const ActionScope &scope, KnowledgeBase &kb) {
    if (effect.kind == lang::EffectKind::Set) {
        Result<expr::Value> v = scope.evaluate(effect.expr, kb);
        if (!v)
            return Status::failure(v.error());
        return kb.setValue(effect.text, std::move(v).value());
    }
    Result<Fact> fact = evaluateFact(effect.expr, scope, kb);
    if (!fact)
        return Status::failure(fact.error());
    return effect.kind == lang::EffectKind::Add ? kb.addFact(fact.value())
                                                : kb.delFact(fact.value());
}

} // namespace

void applyEffect(const lang::Effect &effect,
                 const ActionScope &scope,
                 KnowledgeBase &kb,
                 const std::string &action,
                 const std::string &rule,
                 std::vector<ControlRequest> &requests) {
    auto request = [&](RequestKind kind, std::string text) {
        requests.push_back(ControlRequest{kind, action, rule, std::move(text)});
    };
    switch (effect.kind) {
    case lang::EffectKind::Add:
    case lang::EffectKind::Del:
    case lang::EffectKind::Set: {
        Status applied = applyKbEffect(effect, scope, kb);
        if (!applied)
            request(RequestKind::Alarm, std::string("effect (") + lang::effectKeyword(effect.kind)
                                            + ") not applied: " + applied.error());
        return;
    }
    case lang::EffectKind::Alarm:
        request(RequestKind::Alarm, effect.text);
        return;
    case lang::EffectKind::Stop:
        request(RequestKind::Stop, "");
        return;
    case lang::EffectKind::End:
        request(RequestKind::End, "");
        return;
    case lang::EffectKind::Backup:
        request(RequestKind::Backup, effect.text);
        return;
    case lang::EffectKind::Interrupt:
        request(RequestKind::Interrupt, "");
        return;
    }
}

} // namespace yalta::kb
