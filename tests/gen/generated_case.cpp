#include "generated_case.h"

namespace yalta::gen {

const char *caseKindName(CaseKind kind) {
    switch (kind) {
    case CaseKind::Scripted:
        return "scripted";
    case CaseKind::World:
        return "world";
    case CaseKind::Symbolic:
        return "symbolic";
    }
    return "?";
}

GeneratedCase generateCase(std::uint64_t seed) {
    if (seed % 10 == 7)
        return generateSymbolic(seed);
    if (seed % 5 == 2)
        return generateWorld(seed);
    return generateScripted(seed);
}

} // namespace yalta::gen
