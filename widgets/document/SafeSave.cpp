#include "document/SafeSave.h"

#include "io/SafeWrite.h"

#include <QBuffer>
#include <QImage>
#include <string_view>

namespace prehensile::widgets {

bool writeBytesSafely(const QString& filePath, const QByteArray& bytes, QString* error)
{
    const SafeWriteResult written = writeFileSafely(
        filePath.toStdString(), std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())));
    if (!written.ok() && error != nullptr) {
        *error = QString::fromStdString(written.error);
    }
    return written.ok();
}

bool saveImageSafely(const QImage& image, const QString& filePath, QString* error)
{
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    if (image.isNull() || !image.save(&buffer, "PNG")) {
        if (error != nullptr) {
            *error = QObject::tr("cannot write %1: the image could not be encoded as PNG").arg(filePath);
        }
        return false;
    }
    return writeBytesSafely(filePath, bytes, error);
}

} // namespace prehensile::widgets
