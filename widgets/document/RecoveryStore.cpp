#include "document/RecoveryStore.h"

#include "io/ProjectFile.h"
#include "io/SafeWrite.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLockFile>
#include <QStandardPaths>
#include <algorithm>
#include <exception>

namespace prehensile::widgets {

namespace {

const QString recoverySuffix = QStringLiteral(".recovery.json");
const QString lockSuffix = QStringLiteral(".lock");
const QString formatName = QStringLiteral("prehensile-recovery");
/// The project text escaped as a JSON string, with room to spare.
constexpr qint64 maxRecoveryFileBytes = 4 * static_cast<qint64>(maxProjectFileBytes);

void setError(QString* error, const QString& message)
{
    if (error != nullptr) {
        *error = message;
    }
}

QString stemOf(const QString& fileName, const QString& suffix)
{
    return fileName.endsWith(suffix) ? fileName.chopped(suffix.size()) : fileName;
}

QString lockPathFor(const QString& recoveryFilePath)
{
    const QFileInfo info(recoveryFilePath);
    return info.dir().filePath(stemOf(info.fileName(), recoverySuffix) + lockSuffix);
}

} // namespace

RecoveryStore::RecoveryStore(const QString& folder)
    : folder_(QDir::cleanPath(QFileInfo(folder.isEmpty() ? defaultFolder() : folder).absoluteFilePath())),
      id_(QUuid::createUuid())
{
}

RecoveryStore::~RecoveryStore()
{
    claims_.clear();
    unlock();
}

QString RecoveryStore::defaultFolder()
{
    return QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation) + QStringLiteral("/recovery");
}

QString RecoveryStore::recoveryPath() const
{
    return QDir(folder_).filePath(id_.toString(QUuid::WithoutBraces) + recoverySuffix);
}

QString RecoveryStore::lockPath() const
{
    return QDir(folder_).filePath(id_.toString(QUuid::WithoutBraces) + lockSuffix);
}

std::unique_ptr<QLockFile> RecoveryStore::makeLock(const QString& path) const
{
    auto lock = std::make_unique<QLockFile>(path);
    // A session lasts for hours: a lock is stale only when its process is gone, never by age.
    lock->setStaleLockTime(0);
    return lock;
}

// ---- this session ------------------------------------------------------------------------

bool RecoveryStore::lock(QString* error)
{
    if (isLocked()) {
        return true;
    }
    if (!QDir().mkpath(folder_)) {
        setError(error, QObject::tr("%1: cannot create the recovery folder").arg(folder_));
        return false;
    }
    auto lock = makeLock(lockPath());
    if (!lock->tryLock(0)) {
        setError(error, lock->error() == QLockFile::PermissionError
                            ? QObject::tr("%1: cannot be created (permission denied)").arg(lockPath())
                            : QObject::tr("%1: cannot be locked").arg(lockPath()));
        return false;
    }
    lock_ = std::move(lock);
    return true;
}

bool RecoveryStore::isLocked() const
{
    return lock_ != nullptr && lock_->isLocked();
}

void RecoveryStore::unlock()
{
    lock_.reset(); // ~QLockFile unlocks and deletes the lock file
}

bool RecoveryStore::write(const Grasp& grasp, const QString& originalPath, const QString& displayName, QString* error)
{
    if (!lock(error)) {
        return false;
    }
    QJsonObject object;
    object.insert(QStringLiteral("format"), formatName);
    object.insert(QStringLiteral("version"), formatVersion);
    object.insert(QStringLiteral("originalPath"), originalPath);
    object.insert(QStringLiteral("savedAt"), QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs));
    object.insert(QStringLiteral("displayName"), displayName);
    object.insert(QStringLiteral("project"), QString::fromStdString(serializeProject(grasp)));
    const QByteArray bytes = QJsonDocument(object).toJson(QJsonDocument::Indented);

    const QString path = recoveryPath();
    // Unsaved designs are nobody else's business: owner-only permissions. The bytes read back
    // must parse as JSON before they replace the previous recovery file.
    SafeWriteOptions options;
    options.newFileMode = 0600;
    options.verify = [](std::string_view back) -> std::string {
        QJsonParseError parse{};
        QJsonDocument::fromJson(QByteArray(back.data(), static_cast<qsizetype>(back.size())), &parse);
        return parse.error == QJsonParseError::NoError
                   ? std::string()
                   : "the recovery file read back is not JSON: " + parse.errorString().toStdString();
    };
    const SafeWriteResult written = writeFileSafely(
        path.toStdString(), std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())), options);
    if (!written.ok()) {
        setError(error, QString::fromStdString(written.error));
        return false;
    }
    return true;
}

bool RecoveryStore::remove(QString* error)
{
    const QString path = recoveryPath();
    QFile file(path);
    if (file.exists() && !file.remove()) {
        setError(error, QObject::tr("%1: cannot be deleted: %2").arg(path, file.errorString()));
        return false;
    }
    return true;
}

bool RecoveryStore::hasRecoveryFile() const
{
    return QFileInfo::exists(recoveryPath());
}

// ---- orphans -----------------------------------------------------------------------------

std::vector<RecoveryStore::Entry> RecoveryStore::orphans()
{
    std::vector<Entry> entries;
    const QDir dir(folder_);
    if (!dir.exists()) {
        return entries;
    }
    const QString own = QFileInfo(recoveryPath()).fileName();
    const QFileInfoList files = dir.entryInfoList({QLatin1Char('*') + recoverySuffix}, QDir::Files, QDir::Name);
    for (const QFileInfo& info : files) {
        if (info.fileName() == own) {
            continue;
        }
        const QString path = info.absoluteFilePath();
        if (claims_.count(path) == 0) {
            // tryLock succeeds on a stale lock (the owner died) and where there is no lock;
            // it fails while the owner runs: that entry is left alone.
            auto lock = makeLock(lockPathFor(path));
            if (!lock->tryLock(0)) {
                continue;
            }
            claims_.emplace(path, std::move(lock));
        }
        entries.push_back(read(path));
    }
    removeStaleLocks();
    std::stable_sort(entries.begin(), entries.end(),
                     [](const Entry& a, const Entry& b) { return a.savedAt > b.savedAt; });
    return entries;
}

void RecoveryStore::removeStaleLocks()
{
    // Locks of sessions that died before their first autosave; a live session's is kept.
    const QDir dir(folder_);
    for (const QFileInfo& info : dir.entryInfoList({QLatin1Char('*') + lockSuffix}, QDir::Files)) {
        const QString stem = stemOf(info.fileName(), lockSuffix);
        if (info.absoluteFilePath() == lockPath() || dir.exists(stem + recoverySuffix)) {
            continue;
        }
        auto lock = makeLock(info.absoluteFilePath());
        if (lock->tryLock(0)) {
            lock->unlock();
        }
    }
}

bool RecoveryStore::isClaimed(const Entry& entry) const
{
    return claims_.count(entry.path) != 0;
}

bool RecoveryStore::claim(const Entry& entry, QString* error)
{
    if (isClaimed(entry)) {
        return true;
    }
    if (entry.path == recoveryPath()) {
        setError(error, QObject::tr("%1: belongs to this session").arg(entry.path));
        return false;
    }
    auto lock = makeLock(lockPathFor(entry.path));
    if (!lock->tryLock(0)) {
        setError(error, QObject::tr("%1: in use by a running Prehensile").arg(entry.path));
        return false;
    }
    claims_.emplace(entry.path, std::move(lock));
    return true;
}

bool RecoveryStore::discard(const Entry& entry, QString* error)
{
    if (!claim(entry, error)) {
        return false;
    }
    QFile file(entry.path);
    if (file.exists() && !file.remove()) {
        setError(error, QObject::tr("%1: cannot be deleted: %2").arg(entry.path, file.errorString()));
        return false;
    }
    claims_.erase(entry.path); // deletes the lock file
    return true;
}

bool RecoveryStore::adopt(const Entry& entry, QString* error)
{
    if (!claim(entry, error) || !lock(error)) {
        return false;
    }
    const QString target = recoveryPath();
    if (!remove(error)) {
        return false;
    }
    QFile file(entry.path);
    if (!file.rename(target)) {
        setError(error, QObject::tr("%1: cannot be moved to %2: %3").arg(entry.path, target, file.errorString()));
        return false;
    }
    claims_.erase(entry.path);
    return true;
}

void RecoveryStore::release(const Entry& entry)
{
    claims_.erase(entry.path);
}

// ---- reading -----------------------------------------------------------------------------

RecoveryStore::Entry RecoveryStore::read(const QString& recoveryFilePath)
{
    Entry entry;
    const QFileInfo info(recoveryFilePath);
    entry.path = info.absoluteFilePath();
    entry.lockPath = lockPathFor(entry.path);
    entry.savedAt = info.lastModified().toUTC();
    auto fail = [&entry](const QString& what) {
        entry.error = QStringLiteral("%1: %2").arg(entry.path, what);
        return entry;
    };

    QFile file(entry.path);
    if (!file.open(QIODevice::ReadOnly)) {
        return fail(QObject::tr("cannot be read: %1").arg(file.errorString()));
    }
    if (file.size() > maxRecoveryFileBytes) {
        return fail(QObject::tr("too large for a recovery file (%1 bytes)").arg(file.size()));
    }
    QJsonParseError parseError{};
    const QJsonDocument document = QJsonDocument::fromJson(file.readAll(), &parseError);
    if (parseError.error != QJsonParseError::NoError) {
        return fail(QObject::tr("not valid JSON (offset %1: %2)").arg(parseError.offset).arg(parseError.errorString()));
    }
    if (!document.isObject()) {
        return fail(QObject::tr("not a Prehensile recovery file (expected a JSON object)"));
    }
    const QJsonObject object = document.object();
    if (object.value(QStringLiteral("format")).toString() != formatName) {
        return fail(QObject::tr("not a Prehensile recovery file (\"format\" is not \"%1\")").arg(formatName));
    }
    const qint64 version = object.value(QStringLiteral("version")).toInteger(-1);
    if (version < 1) {
        return fail(QObject::tr("\"version\": expected a positive integer"));
    }
    if (version > formatVersion) {
        return fail(QObject::tr("recovery format version %1 is newer than this Prehensile reads (%2)")
                        .arg(version)
                        .arg(formatVersion));
    }

    // The description of the work comes first, so that even a damaged entry can be named.
    entry.originalPath = object.value(QStringLiteral("originalPath")).toString();
    entry.displayName = object.value(QStringLiteral("displayName")).toString();
    if (entry.displayName.isEmpty()) {
        entry.displayName =
            entry.originalPath.isEmpty() ? QObject::tr("Untitled") : QFileInfo(entry.originalPath).fileName();
    }
    const QDateTime savedAt =
        QDateTime::fromString(object.value(QStringLiteral("savedAt")).toString(), Qt::ISODateWithMs);
    if (savedAt.isValid()) {
        entry.savedAt = savedAt.toUTC();
    }

    const QJsonValue project = object.value(QStringLiteral("project"));
    if (!project.isString()) {
        return fail(QObject::tr("\"project\": expected the project text as a string"));
    }
    LoadResult result;
    try {
        result = parseProject(project.toString().toStdString());
    } catch (const std::exception& e) {
        return fail(QObject::tr("the autosaved project cannot be read: %1").arg(QString::fromUtf8(e.what())));
    }
    if (!result.ok()) {
        return fail(
            QObject::tr("the autosaved project cannot be read: %1").arg(QString::fromStdString(result.error.message)));
    }
    entry.grasp = std::move(result.grasp);
    return entry;
}

} // namespace prehensile::widgets
