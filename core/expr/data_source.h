#pragma once

#include "expr/value.h"

#include <optional>
#include <string>
#include <vector>

namespace yalta::expr {

// Where an expression's data references and relations are read (language.md §4): the
// knowledge base implements it; the interpreter's parameter evaluation reads only the
// values it received with Rval. Reads never change the source.
class DataSource {
public:
    virtual ~DataSource() = default;

    // The value at a data path (`battery`, `bras1.position`), or nothing when there is none.
    virtual std::optional<Value> read(const std::string &path) const = 0;
    // Whether the ground fact (relation args...) holds; nothing when this source cannot
    // answer relations at all.
    virtual std::optional<bool> holds(const std::string &relation,
                                      const std::vector<Value> &args) const = 0;
};

} // namespace yalta::expr
