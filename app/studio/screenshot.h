#pragma once

#include "util/result.h"

#include <QList>
#include <QString>

class QWidget;

namespace yalta::studio {

// Renders the widget, children included, and writes it as a PNG to path (atomically, via
// QSaveFile). The widget should be shown and laid out; the image has its size times the
// device pixel ratio.
Status saveScreenshot(QWidget &widget, const QString &path);
// The same with other windows (Run mode's composite windows) drawn in a row below it,
// since they are top-level windows a grab of the main window does not hold.
Status saveScreenshot(QWidget &widget, const QList<QWidget *> &others, const QString &path);

} // namespace yalta::studio
