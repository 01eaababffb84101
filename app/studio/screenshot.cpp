#include "app/studio/screenshot.h"

#include <QImage>
#include <QPixmap>
#include <QSaveFile>
#include <QWidget>

namespace yalta::studio {

Status saveScreenshot(QWidget &widget, const QString &path) {
    const QImage image = widget.grab().toImage();
    if (image.isNull())
        return Status::failure("cannot render the window");
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return Status::failure("cannot write '" + path.toStdString()
                               + "': " + file.errorString().toStdString());
    if (!image.save(&file, "PNG") || !file.commit())
        return Status::failure("cannot write '" + path.toStdString()
                               + "': " + file.errorString().toStdString());
    return succeeded();
}

} // namespace yalta::studio
