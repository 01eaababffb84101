#include "control/world_checkpoint.h"

#include "exec/sexpr_codec.h"

namespace yalta::control {

namespace {

const lang::SExpr *checkpointItem(const lang::Program &program, const char *head) {
    for (const lang::SExpr &item : program.checkpoint->items)
        if (exec::isForm(item, head))
            return &item;
    return nullptr;
}

} // namespace

std::string checkpointWorldFile(const std::string &checkpointFile) {
    const std::string suffix = ".yalta";
    const bool named =
        checkpointFile.size() > suffix.size()
        && checkpointFile.compare(checkpointFile.size() - suffix.size(), suffix.size(), suffix)
               == 0;
    return (named ? checkpointFile.substr(0, checkpointFile.size() - suffix.size())
                  : checkpointFile)
           + ".world.json";
}

std::string checkpointWorldText(const kb::KnowledgeBase &kb,
                                const std::vector<kb::FaultSpec> &faults,
                                const world::World &world) {
    nlohmann::json saved = kb::worldJson(kb, faults);
    saved["state"] = world.saveState();
    return saved.dump(2) + "\n";
}

Result<exec::ResumeMode> prepareResume(const lang::Program &checkpoint,
                                       const kb::WorldFile &file,
                                       world::World &world,
                                       script::ScriptedEnvironment *script) {
    const lang::SExpr *progress = checkpointItem(checkpoint, "script");
    const bool sameScript = script ? progress && script->sameScript(*progress) : !progress;
    if (!file.worldState || !sameScript || !checkpointItem(checkpoint, "controller"))
        return Result<exec::ResumeMode>::success(exec::ResumeMode::Recovery);
    Status restored = world.restoreState(*file.worldState);
    if (!restored)
        return Result<exec::ResumeMode>::failure(restored.error()); // "world state: /path: ..."
    if (script) {
        restored = script->restore(*progress);
        if (!restored)
            return Result<exec::ResumeMode>::failure(restored.error());
    }
    return Result<exec::ResumeMode>::success(exec::ResumeMode::Exact);
}

} // namespace yalta::control
