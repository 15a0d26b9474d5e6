// The one safe write (core/io/SafeWrite.h) under the faults a user's disk has: full (a file size
// limit, so that the test runs anywhere), read-only, missing folders, a folder in the way, a
// check that refuses the bytes. In every failure the original bytes are unchanged, no temporary
// file is left behind, and the message names the file and the reason in words.
#include "io/SafeWrite.h"
#include "FileSizeLimit.h"
#include "TestGrasps.h"
#include "io/ProjectFile.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <sys/mount.h>
#include <sys/stat.h>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace prehensile;

namespace {

class SafeWriteTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        char name[] = "/tmp/SafeWriteTest-XXXXXX";
        ASSERT_NE(::mkdtemp(name), nullptr);
        dir_ = name;
    }
    void TearDown() override
    {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }

    std::string path(const std::string& name) const { return (dir_ / name).string(); }

    static std::string read(const std::string& file)
    {
        std::ifstream in(file, std::ios::binary);
        std::ostringstream s;
        s << in.rdbuf();
        return s.str();
    }

    static void write(const std::string& file, const std::string& bytes)
    {
        std::ofstream(file, std::ios::binary) << bytes;
    }

    /// The names in the folder: a failed write leaves no temporary file.
    std::vector<std::string> entries() const
    {
        std::vector<std::string> out;
        for (const auto& e : fs::directory_iterator(dir_)) {
            out.push_back(e.path().filename().string());
        }
        std::sort(out.begin(), out.end());
        return out;
    }

    fs::path dir_;
};

std::string bytesOf(std::size_t n)
{
    std::string s(n, '\0');
    for (std::size_t i = 0; i < n; ++i) {
        s[i] = static_cast<char>('a' + i % 26);
    }
    return s;
}

} // namespace

TEST_F(SafeWriteTest, WritesANewFileAndLeavesNoTemporaryFile)
{
    const std::string file = path("new.txt");
    const SafeWriteResult r = writeFileSafely(file, "hello\n");
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_EQ(read(file), "hello\n");
    EXPECT_EQ(entries(), std::vector<std::string>{"new.txt"});
    // A new file gets 0666 less the umask.
    const mode_t mask = ::umask(0);
    ::umask(mask);
    struct stat st {};
    ASSERT_EQ(::stat(file.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0666 & ~mask);
}

// A pipe (or a device such as /dev/full) at the path is not replaced by a plain file: the write
// is refused with the reason and the pipe stays a pipe.
TEST_F(SafeWriteTest, ASpecialFileIsNotReplaced)
{
    const std::string fifo = path("pipe");
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
    const SafeWriteResult r = writeFileSafely(fifo, "hello\n");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error.find("not a regular file"), std::string::npos) << r.error;
    EXPECT_TRUE(fs::is_fifo(fifo));
    EXPECT_EQ(entries(), std::vector<std::string>{"pipe"});
}

TEST_F(SafeWriteTest, AReplacedFileKeepsItsPermissions)
{
    const std::string file = path("kept.txt");
    write(file, "old");
    ASSERT_EQ(::chmod(file.c_str(), 0640), 0);
    ASSERT_TRUE(writeFileSafely(file, "new").ok());
    EXPECT_EQ(read(file), "new");
    struct stat st {};
    ASSERT_EQ(::stat(file.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0640u);
}

TEST_F(SafeWriteTest, APrivateFileIsOwnerOnly)
{
    SafeWriteOptions options;
    options.newFileMode = 0600;
    const std::string file = path("private.txt");
    ASSERT_TRUE(writeFileSafely(file, "secret", options).ok());
    struct stat st {};
    ASSERT_EQ(::stat(file.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0600u);
}

TEST_F(SafeWriteTest, AFullDiskLeavesTheOriginalUntouched)
{
    // Three sizes against a disk that fills up at 4 KiB: a small file that a buffered writer
    // would hold until close (the 0-byte project of the first release), one that crosses the
    // limit part-way, and one far past it.
    const std::string original = bytesOf(6000);
    for (const std::size_t size : {std::size_t{200}, std::size_t{4100}, std::size_t{100000}}) {
        const std::string file = path("project.grasp.json");
        write(file, original);
        SafeWriteResult r;
        {
            // 200 bytes fit under 4 KiB: for them the disk is already full (limit 0).
            test::FileSizeLimit full(size == 200 ? 0 : 4096);
            ASSERT_TRUE(full.ok());
            r = writeFileSafely(file, bytesOf(size));
        }
        ASSERT_FALSE(r.ok()) << size;
        EXPECT_EQ(read(file), original) << size;
        EXPECT_EQ(entries(), std::vector<std::string>{"project.grasp.json"}) << size;
        EXPECT_EQ(r.error.rfind("cannot write " + file + ": File too large (writing the temporary file ", 0), 0u)
            << r.error;
        EXPECT_NE(r.error.find("the existing file is unchanged"), std::string::npos) << r.error;
    }
}

TEST_F(SafeWriteTest, AReadOnlyFolderIsRefusedWithTheReason)
{
    // Root ignores permission bits, so as root the folder is a read-only file system of its own.
    const std::string folder = path("readonly");
    ASSERT_TRUE(fs::create_directory(folder));
    const std::string file = folder + "/project.grasp.json";
    write(file, "original");
    const bool root = ::geteuid() == 0;
    if (root) {
        ASSERT_EQ(::mount(folder.c_str(), folder.c_str(), nullptr, MS_BIND, nullptr), 0) << std::strerror(errno);
        ASSERT_EQ(::mount(nullptr, folder.c_str(), nullptr, MS_BIND | MS_REMOUNT | MS_RDONLY, nullptr), 0)
            << std::strerror(errno);
    } else {
        ASSERT_EQ(::chmod(folder.c_str(), 0555), 0);
    }
    const SafeWriteResult replace = writeFileSafely(file, "new bytes");
    const SafeWriteResult create = writeFileSafely(folder + "/other.json", "new bytes");
    if (root) {
        ::umount(folder.c_str());
    } else {
        ::chmod(folder.c_str(), 0755);
    }
    const std::string reason = root ? "Read-only file system" : "Permission denied";
    ASSERT_FALSE(replace.ok());
    EXPECT_EQ(replace.error.rfind("cannot write " + file + ": " + reason, 0), 0u) << replace.error;
    ASSERT_FALSE(create.ok());
    EXPECT_EQ(create.error.rfind("cannot write " + folder + "/other.json: " + reason, 0), 0u) << create.error;
    EXPECT_EQ(read(file), "original");
    EXPECT_FALSE(fs::exists(folder + "/other.json"));
}

TEST_F(SafeWriteTest, AMissingFolderOrAFolderInTheWayIsNamed)
{
    const std::string missing = path("no-such-folder") + "/a.json";
    const SafeWriteResult r = writeFileSafely(missing, "x");
    EXPECT_EQ(r.error, "cannot write " + missing + ": the folder " + path("no-such-folder") + " does not exist");
    ASSERT_TRUE(fs::create_directory(path("taken")));
    const SafeWriteResult f = writeFileSafely(path("taken"), "x");
    EXPECT_EQ(f.error, "cannot write " + path("taken") + ": it is a folder");
    EXPECT_EQ(writeFileSafely("", "x").error, "cannot write: no file name given");
}

TEST_F(SafeWriteTest, ACheckThatRefusesTheBytesKeepsTheOriginal)
{
    const std::string file = path("checked.json");
    write(file, "original");
    SafeWriteOptions options;
    options.verify = [](std::string_view bytes) {
        return bytes == "good" ? std::string() : "not good: " + std::string(bytes);
    };
    const SafeWriteResult bad = writeFileSafely(file, "bad", options);
    EXPECT_EQ(bad.error.rfind("cannot write " + file + ": not good: bad (checking the temporary file ", 0), 0u)
        << bad.error;
    EXPECT_EQ(read(file), "original");
    EXPECT_EQ(entries(), std::vector<std::string>{"checked.json"});
    EXPECT_TRUE(writeFileSafely(file, "good", options).ok());
    EXPECT_EQ(read(file), "good");
}

TEST_F(SafeWriteTest, ASymbolicLinkIsFollowedAndKept)
{
    const std::string target = path("target.json");
    const std::string link = path("link.json");
    write(target, "old");
    fs::create_symlink("target.json", link);
    ASSERT_TRUE(writeFileSafely(link, "new").ok());
    EXPECT_TRUE(fs::is_symlink(link));
    EXPECT_EQ(read(target), "new");
}

TEST_F(SafeWriteTest, AProjectSaveOnAFullDiskKeepsTheProject)
{
    const std::string file = path("paper.grasp.json");
    const std::string original = serializeProject(test::paperExample());
    write(file, original);
    Grasp changed = test::paperExample();
    changed.name = "changed";
    SafeWriteResult r;
    {
        test::FileSizeLimit full(0);
        r = saveProjectFile(file, changed);
    }
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error.find("File too large"), std::string::npos) << r.error;
    EXPECT_EQ(read(file), original);
    ASSERT_TRUE(saveProjectFile(file, changed).ok());
    const LoadResult back = loadProjectFile(file);
    ASSERT_TRUE(back.ok()) << back.error.message;
    EXPECT_EQ(back.grasp->name, "changed");
}

// The streaming safe write (SafeFileStream): many pieces, one file; until commit() the target
// keeps its bytes, and a full disk midway leaves it as it was with no temporary file.
TEST_F(SafeWriteTest, AStreamWritesPieceByPieceAndReplacesOnlyAtCommit)
{
    const std::string file = path("results.jsonl");
    write(file, "earlier\n");
    SafeFileStream out;
    ASSERT_TRUE(out.open(file).ok());
    std::string all;
    for (int k = 0; k < 200; ++k) {
        const std::string piece = bytesOf(1000 + static_cast<std::size_t>(k)) + "\n";
        ASSERT_TRUE(out.write(piece)) << out.error();
        all += piece;
        if (k == 100) {
            EXPECT_EQ(read(file), "earlier\n"); // not yet replaced
        }
    }
    EXPECT_EQ(out.size(), all.size());
    const SafeWriteResult r = out.commit();
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_EQ(read(file), all);
    EXPECT_EQ(entries(), std::vector<std::string>{"results.jsonl"});
}

TEST_F(SafeWriteTest, AStreamOnAFullDiskLeavesTheTargetAndNoTemporaryFile)
{
    const std::string file = path("results.jsonl");
    write(file, "earlier\n");
    SafeFileStream out;
    ASSERT_TRUE(out.open(file).ok());
    bool failed = false;
    {
        test::FileSizeLimit limit(64 * 1024);
        ASSERT_TRUE(limit.ok());
        for (int k = 0; k < 100 && !failed; ++k) {
            failed = !out.write(bytesOf(4096));
        }
    }
    ASSERT_TRUE(failed);
    EXPECT_NE(out.error().find("File too large"), std::string::npos) << out.error();
    EXPECT_NE(out.error().find(file), std::string::npos) << out.error();
    const SafeWriteResult r = out.commit();
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(read(file), "earlier\n");
    EXPECT_EQ(entries(), std::vector<std::string>{"results.jsonl"});
}

TEST_F(SafeWriteTest, AnAbandonedStreamLeavesNothing)
{
    const std::string file = path("never.jsonl");
    {
        SafeFileStream out;
        ASSERT_TRUE(out.open(file).ok());
        ASSERT_TRUE(out.write("half a result"));
    } // destroyed without commit
    EXPECT_TRUE(entries().empty());
    SafeFileStream folder;
    const SafeWriteResult r = folder.open((dir_ / "missing" / "x.jsonl").string());
    EXPECT_FALSE(r.ok());
    EXPECT_NE(r.error.find("does not exist"), std::string::npos) << r.error;
    EXPECT_FALSE(folder.write("x"));
}
