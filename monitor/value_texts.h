#pragma once

#include "expr/value.h"

#include <QString>

namespace yalta::monitor {

// How Run mode's views write a value (issue 18): for reading, numbers with a few
// significant digits (`-0.25`, not `-0.25000000000000006`), vectors as `(vec x y z)`; and
// exactly, as the operator types it back (kb/value_text.h: strings quoted, every digit of
// a number), for the tooltips and the editors. The KB view and the world view share them;
// the trace and the files keep the exact values.
QString readableValueText(const expr::Value &value);
QString readableNumberText(double number);
QString exactValueText(const expr::Value &value);

} // namespace yalta::monitor
