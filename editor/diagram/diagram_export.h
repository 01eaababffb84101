#pragma once

#include "util/result.h"

#include <QString>

class QGraphicsScene;
class QImage;

namespace yalta::editor::diagram {

// The whole scene as a vector drawing, written atomically.
Status exportSvg(QGraphicsScene &scene, const QString &path);
// The whole scene at zoom 1 (times scale) as a PNG image, written atomically.
Status exportPng(QGraphicsScene &scene, const QString &path, double scale = 1.0);
// The whole scene rendered into an image of its size times scale.
QImage renderScene(QGraphicsScene &scene, double scale);

} // namespace yalta::editor::diagram
