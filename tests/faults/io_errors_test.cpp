// Outputs that cannot be written are I/O errors (exit 5), not device errors: the message names
// the path and the operating system's reason, no temporary file is left, and a batch goes on
// to its next scene. Running as root ignores permission bits, so the unwritable places used
// here are ones root cannot write either: a path under a regular file (ENOTDIR), a folder
// given as the output (EISDIR), a file size limit (EFBIG, `ulimit -f` with SIGXFSZ ignored),
// sysfs (which refuses new files to everyone), and, where the machine lets a test mount in a
// private mount namespace (`unshare -m`), a full tmpfs (ENOSPC) and a read-only one (EROFS).
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "image/image_io.h"
#include "support/image_compare.h"
#include "support/run_command.h"

namespace obscura::test {
namespace {

namespace fs = std::filesystem;

std::string render() { return binary("obscura-render"); }
std::string scene() { return sourcePath("scenes/showcase.gltf"); }

// A fresh folder of the test's own under the test output.
fs::path freshFolder(const std::string& name) {
    const fs::path dir = fs::path(outputDir()) / "io_errors" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

// Files whose names mark them as atomic_file's temporaries.
int temporaryFilesIn(const fs::path& dir) {
    int n = 0;
    std::error_code ec;
    for (const auto& e : fs::recursive_directory_iterator(dir, ec))
        n += e.path().filename().string().find(".tmp-") != std::string::npos;
    return n;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(IoErrors, OutputUnderARegularFileIsAnIoErrorNamingThePath) {
    const fs::path dir = freshFolder("under_file");
    std::ofstream(dir / "plain").put('x');
    const std::string out = (dir / "plain" / "out.png").string();
    auto r = runCommand(render() + " " + scene() + " -o " + out + " --width 64 --height 64");
    EXPECT_EQ(r.exitCode, 5) << r.output;
    EXPECT_TRUE(contains(r.output, "I/O error: cannot write " + out + ": Not a directory")) << r.output;
    EXPECT_FALSE(contains(r.output, "device error")) << r.output;
}

TEST(IoErrors, OutputThatIsAFolderIsAnIoErrorAndLeavesNoTemporaryFile) {
    const fs::path dir = freshFolder("is_folder");
    const fs::path out = dir / "out.png";
    fs::create_directories(out / "inside");
    auto r = runCommand(render() + " " + scene() + " -o " + out.string() + " --width 64 --height 64");
    EXPECT_EQ(r.exitCode, 5) << r.output;
    EXPECT_TRUE(contains(r.output, "cannot write " + out.string() + ": Is a directory")) << r.output;
    EXPECT_EQ(temporaryFilesIn(dir), 0);
    EXPECT_TRUE(fs::is_directory(out / "inside"));
}

// EFBIG in the middle of the PNG's rows: before, libspng's "stream error" was a device error.
TEST(IoErrors, FileSizeLimitIsAnIoErrorWithTheReasonAndNoPartialFile) {
    const fs::path dir = freshFolder("size_limit");
    const fs::path out = dir / "out.png";
    auto r = runCommand("trap '' XFSZ; ulimit -f 4; " + render() + " " + scene() + " -o " + out.string() +
                        " --width 256 --height 256");
    EXPECT_EQ(r.exitCode, 5) << r.output;
    EXPECT_TRUE(contains(r.output, "I/O error: cannot write ")) << r.output;
    EXPECT_TRUE(contains(r.output, out.string() + ": File too large")) << r.output;
    EXPECT_FALSE(fs::exists(out));
    EXPECT_EQ(temporaryFilesIn(dir), 0);
}

// The Radiance HDR of --float-output cut short by the size limit: stb's own file writer ignored
// failed writes and the truncated file was renamed into place.
TEST(IoErrors, FloatOutputCutShortIsAnIoErrorAndNoFile) {
    const fs::path dir = freshFolder("float_output");
    const fs::path out = dir / "out.hdr";
    auto r = runCommand("trap '' XFSZ; ulimit -f 4; " + render() + " " + scene() + " --float-output " + out.string() +
                        " --width 128 --height 128");
    EXPECT_EQ(r.exitCode, 5) << r.output;
    EXPECT_TRUE(contains(r.output, "I/O error: cannot write " + out.string() + ": File too large")) << r.output;
    EXPECT_FALSE(fs::exists(out));
    EXPECT_EQ(temporaryFilesIn(dir), 0);
}

TEST(IoErrors, FolderNoOneMayWriteIsAnIoError) {
    std::error_code ec;
    if (!fs::is_directory("/sys/kernel", ec)) GTEST_SKIP() << "no /sys on this machine";
    auto r = runCommand(render() + " " + scene() + " -o /sys/kernel/obscura-out.png --width 64 --height 64");
    EXPECT_EQ(r.exitCode, 5) << r.output;
    EXPECT_TRUE(contains(r.output, "cannot write /sys/kernel/obscura-out.png: ")) << r.output;
}

// A batch goes on past a scene whose output cannot be written, with the I/O error in its line,
// the summary and the JUnit report; the exit code is 5.
TEST(IoErrors, BatchGoesOnToTheNextSceneAndReportsTheIoError) {
    const fs::path dir = freshFolder("batch");
    std::ofstream(dir / "plain").put('x');
    const std::string bad = (dir / "plain" / "a.png").string(), good = (dir / "b.png").string();
    const std::string junit = (dir / "junit.xml").string();
    auto r = runCommand(render() + " " + scene() + " -o " + bad + " " + scene() + " -o " + good +
                        " --width 64 --height 64 --junit " + junit);
    EXPECT_EQ(r.exitCode, 5) << r.output;
    EXPECT_TRUE(contains(r.output, "(I/O, exit 5)")) << r.output;
    EXPECT_TRUE(contains(r.output, "2 scenes: 1 I/O error, 1 rendered; exit code 5")) << r.output;
    EXPECT_EQ(readPng(good).width, 64u);
    std::ifstream in(junit);
    const std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_TRUE(contains(xml, "<error type=\"IoError\"")) << xml;
}

TEST(IoErrors, ReportsAndStatsThatCannotBeWrittenAreIoErrors) {
    const fs::path dir = freshFolder("reports");
    const std::string png = (dir / "a.png").string();
    fs::create_directories(dir / "junit.xml");
    auto junit =
        runCommand(render() + " " + scene() + " -o " + png + " --width 64 --height 64 --junit " + (dir / "junit.xml").string());
    EXPECT_EQ(junit.exitCode, 5) << junit.output;
    EXPECT_TRUE(contains(junit.output, "I/O error: cannot write " + (dir / "junit.xml").string() + ": Is a directory"))
        << junit.output;
    std::ofstream(dir / "plain").put('x');
    const std::string html = (dir / "plain" / "index.html").string();
    auto page = runCommand(render() + " " + scene() + " -o " + png + " --width 64 --height 64 --html " + html);
    EXPECT_EQ(page.exitCode, 5) << page.output;
    // The page's images folder (html_report.h) is made first, beside the page: its path and the reason.
    EXPECT_TRUE(
        contains(page.output, "cannot create the folder " + (dir / "plain" / "index-images").string() + ": Not a directory"))
        << page.output;
    const std::string stats = (dir / "plain" / "stats.json").string();
    auto st = runCommand(render() + " " + scene() + " -o " + png + " --width 64 --height 64 --stats " + stats);
    EXPECT_EQ(st.exitCode, 5) << st.output;
    EXPECT_TRUE(contains(st.output, "cannot write " + stats)) << st.output;
    EXPECT_EQ(temporaryFilesIn(dir), 0);
}

TEST(IoErrors, DumpMapsIntoAFolderThatCannotBeMadeIsAnIoError) {
    const fs::path dir = freshFolder("dump_maps");
    std::ofstream(dir / "plain").put('x');
    const std::string maps = (dir / "plain" / "maps").string();
    auto r =
        runCommand(render() + " " + scene() + " -o " + (dir / "a.png").string() + " --width 64 --height 64 --dump-maps " + maps);
    EXPECT_EQ(r.exitCode, 5) << r.output;
    EXPECT_TRUE(contains(r.output, "I/O error: cannot create the folder " + maps + ": ")) << r.output;
}

// A tmpfs of its own in a private mount namespace, where the machine allows it (root with
// CAP_SYS_ADMIN); elsewhere these two skip.
bool canMountTmpfs() {
    return runCommand("unshare -m sh -c 'd=$(mktemp -d) && mount -t tmpfs -o size=64k tmpfs $d && umount $d && rmdir $d'")
               .exitCode == 0;
}

TEST(IoErrors, FullDiskIsAnIoErrorWithNoSpaceLeft) {
    if (!canMountTmpfs()) GTEST_SKIP() << "cannot mount a tmpfs in a private mount namespace here";
    const fs::path dir = freshFolder("full_disk");
    const std::string mnt = (dir / "mnt").string();
    fs::create_directories(mnt);
    auto r = runCommand("unshare -m sh -c 'mount -t tmpfs -o size=16k tmpfs " + mnt + " && " + render() + " " + scene() + " -o " +
                        mnt + "/out.png --width 256 --height 256; code=$?; ls -a " + mnt + "; exit $code'");
    EXPECT_EQ(r.exitCode, 5) << r.output;
    EXPECT_TRUE(contains(r.output, "I/O error: cannot write ")) << r.output;
    EXPECT_TRUE(contains(r.output, mnt + "/out.png: No space left on device")) << r.output;
    EXPECT_FALSE(contains(r.output, ".tmp-")) << r.output;
    EXPECT_FALSE(contains(r.output, "\nout.png")) << r.output;
}

TEST(IoErrors, ReadOnlyFileSystemIsAnIoError) {
    if (!canMountTmpfs()) GTEST_SKIP() << "cannot mount a tmpfs in a private mount namespace here";
    const fs::path dir = freshFolder("read_only");
    const std::string mnt = (dir / "mnt").string();
    fs::create_directories(mnt);
    auto r = runCommand("unshare -m sh -c 'mount -t tmpfs -o ro,size=16k tmpfs " + mnt + " && " + render() + " " + scene() +
                        " -o " + mnt + "/out.png --width 64 --height 64'");
    EXPECT_EQ(r.exitCode, 5) << r.output;
    EXPECT_TRUE(contains(r.output, "cannot write " + mnt + "/out.png: Read-only file system")) << r.output;
}

} // namespace
} // namespace obscura::test
