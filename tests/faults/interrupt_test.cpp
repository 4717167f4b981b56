// An interrupted batch ends cleanly: SIGINT or SIGTERM sent to a real obscura-render batch
// lets the scene in flight finish, runs no more, prints the summary, writes the JUnit and HTML
// reports with the scenes not run marked as such, leaves no temporary file and exits 128 + the
// signal (130, 143).
#include <csignal>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "image/image_io.h"
#include "support/image_compare.h"
#include "support/run_command.h"

namespace obscura::test {
namespace {

namespace fs = std::filesystem;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string readText(const fs::path& file) {
    std::ifstream in(file);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// A command run through /bin/sh -c "exec ..." (so its pid is the program's), its output read
// from a pipe as it comes.
class RunningCommand {
public:
    explicit RunningCommand(const std::string& command) {
        int fds[2];
        if (pipe(fds) != 0) return;
        pid_ = fork();
        if (pid_ == 0) {
            dup2(fds[1], 1);
            dup2(fds[1], 2);
            close(fds[0]);
            close(fds[1]);
            execl("/bin/sh", "sh", "-c", ("exec " + command).c_str(), static_cast<char*>(nullptr));
            _exit(127);
        }
        close(fds[1]);
        out_ = fds[0];
    }
    ~RunningCommand() {
        if (out_ >= 0) close(out_);
        if (pid_ > 0 && !waited_) {
            kill(pid_, SIGKILL);
            waitpid(pid_, nullptr, 0);
        }
    }
    // Reads until the output holds `text` (true) or ends (false).
    bool readUntil(const std::string& text) {
        while (!contains(output_, text)) {
            char buffer[4096];
            const ssize_t n = read(out_, buffer, sizeof buffer);
            if (n <= 0) return false;
            output_.append(buffer, size_t(n));
        }
        return true;
    }
    void signal(int number) { kill(pid_, number); }
    // Reads to the end and waits: the exit code, or 128 + the signal that ended it.
    int finish() {
        readUntil(std::string(1, '\0'));
        int status = 0;
        waitpid(pid_, &status, 0);
        waited_ = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }
    const std::string& output() const { return output_; }

private:
    pid_t pid_ = -1;
    int out_ = -1;
    bool waited_ = false;
    std::string output_;
};

int temporaryFilesIn(const fs::path& dir) {
    int n = 0;
    for (const auto& e : fs::recursive_directory_iterator(dir)) n += contains(e.path().filename().string(), ".tmp-");
    return n;
}

// A list of `count` small scenes rendering into DIR/out, with JUnit and HTML reports.
std::string batchCommand(const fs::path& dir, int count) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ofstream list(dir / "scenes.list");
    for (int i = 0; i < count; ++i) list << sourcePath("scenes/gltf_plain.gltf") << " s" << i << ".png\n";
    return binary("obscura-render") + " --list " + (dir / "scenes.list").string() + " --out-dir " + (dir / "out").string() +
           " --width 64 --height 64 --junit " + (dir / "junit.xml").string() + " --html " + (dir / "report.html").string();
}

class Interrupted : public ::testing::TestWithParam<int> {};

TEST_P(Interrupted, BatchEndsWithSummaryReportsAndTheSignalsExitCode) {
    const int signal = GetParam();
    const std::string name = signal == SIGINT ? "SIGINT" : "SIGTERM";
    const fs::path dir = fs::path(outputDir()) / "interrupt" / name;
    const int count = 40;
    RunningCommand run(batchCommand(dir, count));
    ASSERT_TRUE(run.readUntil("OK ")) << run.output();
    run.signal(signal);
    const int code = run.finish();
    const std::string& out = run.output();
    EXPECT_EQ(code, 128 + signal) << out;

    // Each scene that printed its line has its whole PNG; the rest are not run.
    int done = 0;
    for (size_t at = 0; (at = out.find("OK ", at)) != std::string::npos; ++at) ++done;
    EXPECT_GE(done, 1);
    EXPECT_LT(done, count) << "the batch went on after the signal";
    const std::regex summary(std::to_string(count) + " scenes: " + std::to_string(done) + " rendered, " +
                             std::to_string(count - done) + " not run \\(interrupted by " + name + "\\); exit code " +
                             std::to_string(128 + signal));
    EXPECT_TRUE(std::regex_search(out, summary)) << out;
    int pngs = 0;
    for (const auto& e : fs::directory_iterator(dir / "out")) {
        EXPECT_EQ(readPng(e.path()).width, 64u) << e.path();
        ++pngs;
    }
    EXPECT_EQ(pngs, done);
    EXPECT_EQ(temporaryFilesIn(dir), 0);

    const std::string xml = readText(dir / "junit.xml");
    EXPECT_TRUE(
        contains(xml, "tests=\"" + std::to_string(count) + "\" failures=\"0\" errors=\"" + std::to_string(count - done) + "\""))
        << xml;
    EXPECT_TRUE(contains(xml, "<error type=\"NotRun\" message=\"not run: the batch was interrupted by " + name + "\""));
    const std::string schemas = std::string(OBSCURA_BUILD_DIR) + "/node_modules/mocha-junit-reporter/test/resources/";
    for (const char* xsd : {"JUnit.xsd", "jenkins-junit.xsd"})
        if (fs::exists(schemas + xsd)) {
            const auto lint = runCommand("xmllint --noout --schema " + schemas + xsd + " " + (dir / "junit.xml").string());
            EXPECT_EQ(lint.exitCode, 0) << xsd << ":\n" << lint.output;
        }
    const std::string html = readText(dir / "report.html");
    EXPECT_TRUE(contains(html, "NOT-RUN</span>")) << html;
    EXPECT_TRUE(contains(html, "OK</span>")) << html;
}

INSTANTIATE_TEST_SUITE_P(Signals, Interrupted, ::testing::Values(SIGINT, SIGTERM),
                         [](const ::testing::TestParamInfo<int>& info) { return info.param == SIGINT ? "SIGINT" : "SIGTERM"; });

// A second signal does not wait for the scene in flight: the process ends by the signal, and
// still no temporary file is left.
TEST(Interrupted, SecondSignalEndsAtOnceLeavingNoTemporaryFile) {
    const fs::path dir = fs::path(outputDir()) / "interrupt" / "twice";
    RunningCommand run(batchCommand(dir, 40));
    ASSERT_TRUE(run.readUntil("OK ")) << run.output();
    run.signal(SIGTERM);
    run.signal(SIGTERM);
    const int code = run.finish();
    EXPECT_TRUE(code == 143) << code << "\n" << run.output();
    EXPECT_EQ(temporaryFilesIn(dir), 0);
}

} // namespace
} // namespace obscura::test
