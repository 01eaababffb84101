#pragma once

#include "expr/data_source.h"
#include "expr/value.h"
#include "kb/fact.h"
#include "util/result.h"

#include <string_view>

namespace yalta::kb {

// A value or a fact the operator types (the monitor's KB view), read with the language's
// expression rules (language.md §4) and evaluated over `data`: `0.3`, `true`, `"male"`,
// `(vec 0.5 0 0.3)`, `(+ *battery 10)`, `*male.position`. The text must hold exactly one
// expression; an error says where in the text ("column 7: ...") and why.
Result<expr::Value> parseValueText(std::string_view text, const expr::DataSource &data);

// A ground fact, `(holds "bras1" "male")`: a relation name and arguments, each an
// expression evaluated as above.
Result<Fact> parseFactText(std::string_view text, const expr::DataSource &data);

} // namespace yalta::kb
