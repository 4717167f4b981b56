#include "util/atomic_file.h"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <unistd.h>

#include "util/error.h"

namespace obscura {

namespace {

std::filesystem::path temporaryBeside(const std::filesystem::path& file) {
    static std::atomic<unsigned> counter{0};
    std::filesystem::path tmp = file;
    tmp.replace_filename("." + file.filename().string() + ".tmp-" + std::to_string(getpid()) + "-" + std::to_string(counter++));
    return tmp;
}

// The temporaries being written, where a signal handler can read them: a slot is claimed
// (state 1), filled, then published (state 2); the handler unlinks published slots only.
struct TemporarySlot {
    std::atomic<int> state{0};
    char path[4096];
};
constexpr size_t kTemporarySlots = 32;
TemporarySlot temporarySlots[kTemporarySlots];

// Registers `tmp` for the life of the object (a path too long for a slot, or every slot
// taken, is simply not registered).
class TemporaryRegistration {
public:
    explicit TemporaryRegistration(const std::filesystem::path& tmp) {
        const std::string& text = tmp.native();
        if (text.size() >= sizeof(TemporarySlot::path)) return;
        for (auto& s : temporarySlots) {
            int expected = 0;
            if (s.state.compare_exchange_strong(expected, 1)) {
                std::memcpy(s.path, text.c_str(), text.size() + 1);
                s.state.store(2);
                slot_ = &s;
                return;
            }
        }
    }
    ~TemporaryRegistration() {
        if (slot_) slot_->state.store(0);
    }
    TemporaryRegistration(const TemporaryRegistration&) = delete;
    TemporaryRegistration& operator=(const TemporaryRegistration&) = delete;

private:
    TemporarySlot* slot_ = nullptr;
};

} // namespace

void removeTemporaryFilesInProgress() {
    for (auto& s : temporarySlots)
        if (s.state.load() == 2) ::unlink(s.path);
}

void writeFileAtomically(const std::filesystem::path& file, const std::function<void(const std::filesystem::path&)>& write) {
    const std::filesystem::path tmp = temporaryBeside(file);
    TemporaryRegistration registration(tmp);
    try {
        write(tmp);
    } catch (...) {
        std::error_code ignored;
        std::filesystem::remove(tmp, ignored);
        throw;
    }
    if (std::rename(tmp.c_str(), file.c_str()) != 0) {
        const int reason = errno;
        std::error_code ignored;
        std::filesystem::remove(tmp, ignored);
        throw ioError("write", file, reason);
    }
}

void writeTextFile(const std::filesystem::path& file, const std::string& text) {
    writeFileAtomically(file, [&](const std::filesystem::path& tmp) {
        std::unique_ptr<FILE, decltype(&std::fclose)> out(std::fopen(tmp.c_str(), "wb"), std::fclose);
        if (!out) throw ioError("write", file, errno);
        if (std::fwrite(text.data(), 1, text.size(), out.get()) != text.size() || std::fflush(out.get()) != 0)
            throw ioError("write", file, errno);
        if (std::fclose(out.release()) != 0) throw ioError("write", file, errno);
    });
}

} // namespace obscura
