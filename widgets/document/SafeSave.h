#pragma once

#include <QByteArray>
#include <QString>

class QImage;

namespace prehensile::widgets {

/// The editor's side of core's writeFileSafely (temporary file, checked writes, fsync, read
/// back, rename, folder fsync): every file the editor writes that is not a project goes
/// through here. False with `error` set to the whole message (file and reason) on failure;
/// the file on disk is then unchanged.
bool writeBytesSafely(const QString& filePath, const QByteArray& bytes, QString* error);

/// Encodes `image` as PNG in memory and writes it with writeBytesSafely.
bool saveImageSafely(const QImage& image, const QString& filePath, QString* error);

} // namespace prehensile::widgets
