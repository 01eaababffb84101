#include "editor/diagram/diagram_export.h"

#include "editor/diagram/paper_scene.h"

#include <QBuffer>
#include <QGraphicsScene>
#include <QImage>
#include <QPainter>
#include <QSaveFile>
#include <QSvgGenerator>
#include <algorithm>
#include <cmath>

namespace yalta::editor::diagram {

namespace {

Status writeAtomically(const QString &path, const QByteArray &bytes) {
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit())
        return Status::failure("cannot write '" + path.toStdString()
                               + "': " + file.errorString().toStdString());
    return succeeded();
}

// An export is on paper whatever the theme (docs/decisions.md): the scene is put on paper
// for the export's duration, then back as it was.
class OnPaper {
public:
    explicit OnPaper(QGraphicsScene &scene)
        : m_scene(qobject_cast<PaperScene *>(&scene))
        , m_was(m_scene && m_scene->onPaper()) {
        if (m_scene)
            m_scene->setOnPaper(true);
    }
    ~OnPaper() {
        if (m_scene)
            m_scene->setOnPaper(m_was);
    }
    OnPaper(const OnPaper &) = delete;
    OnPaper &operator=(const OnPaper &) = delete;

private:
    PaperScene *m_scene;
    bool m_was;
};

} // namespace

Status exportSvg(QGraphicsScene &scene, const QString &path) {
    const OnPaper paper(scene);
    const QRectF source = scene.sceneRect();
    QBuffer buffer;
    buffer.open(QIODevice::WriteOnly);
    QSvgGenerator generator;
    generator.setOutputDevice(&buffer);
    generator.setSize(source.size().toSize());
    generator.setViewBox(QRectF(QPointF(0, 0), source.size()));
    generator.setTitle(QStringLiteral("YALTA plan"));
    {
        QPainter painter(&generator);
        // Full detail whatever the size: an SVG is meant to be zoomed into.
        scene.render(&painter, QRectF(QPointF(0, 0), source.size()), source);
    }
    return writeAtomically(path, buffer.data());
}

QImage renderScene(QGraphicsScene &scene, double scale) {
    const OnPaper paper(scene);
    const QRectF source = scene.sceneRect();
    QImage image(std::max(1, static_cast<int>(std::ceil(source.width() * scale))),
                 std::max(1, static_cast<int>(std::ceil(source.height() * scale))),
                 QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::white);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setRenderHint(QPainter::TextAntialiasing);
    scene.render(&painter, QRectF(image.rect()), source);
    return image;
}

Status exportPng(QGraphicsScene &scene, const QString &path, double scale) {
    const QImage image = renderScene(scene, scale);
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    if (!image.save(&buffer, "PNG"))
        return Status::failure("cannot encode the diagram as PNG");
    return writeAtomically(path, bytes);
}

} // namespace yalta::editor::diagram
