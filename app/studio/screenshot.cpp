#include "app/studio/screenshot.h"

#include <QImage>
#include <QPainter>
#include <QPixmap>
#include <QSaveFile>
#include <QWidget>

namespace yalta::studio {

namespace {

Status saveImage(const QImage &image, const QString &path) {
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return Status::failure("cannot write '" + path.toStdString()
                               + "': " + file.errorString().toStdString());
    if (!image.save(&file, "PNG") || !file.commit())
        return Status::failure("cannot write '" + path.toStdString()
                               + "': " + file.errorString().toStdString());
    return succeeded();
}

} // namespace

Status saveScreenshot(QWidget &widget, const QString &path) {
    return saveScreenshot(widget, {}, path);
}

Status saveScreenshot(QWidget &widget, const QList<QWidget *> &others, const QString &path) {
    const QImage main = widget.grab().toImage();
    if (main.isNull())
        return Status::failure("cannot render the window");
    if (others.isEmpty())
        return saveImage(main, path);
    constexpr int kGap = 8;
    QList<QImage> row;
    int width = 0;
    int height = 0;
    for (QWidget *other : others) {
        row.append(other->grab().toImage());
        width += row.last().width() + kGap;
        height = std::max(height, row.last().height());
    }
    QImage image(std::max(main.width(), width), main.height() + kGap + height,
                 QImage::Format_ARGB32);
    image.fill(Qt::darkGray);
    QPainter painter(&image);
    painter.drawImage(0, 0, main);
    int x = 0;
    for (const QImage &shot : row) {
        painter.drawImage(x, main.height() + kGap, shot);
        x += shot.width() + kGap;
    }
    painter.end();
    return saveImage(image, path);
}

} // namespace yalta::studio
