#pragma once

#include "util/result.h"

#include <QString>

class QWidget;

namespace yalta::studio {

// Renders the widget, children included, and writes it as a PNG to path (atomically, via
// QSaveFile). The widget should be shown and laid out; the image has its size times the
// device pixel ratio.
Status saveScreenshot(QWidget &widget, const QString &path);

} // namespace yalta::studio
