#pragma once
// PNG encoding (8-bit RGBA, lossless) with libspng, row by row: a caller that produces the
// image in bands (a readback through a small staging buffer) never holds a whole copy of it.
// Speed over size: zlib's fastest level and no row filter (the choice and its figures are in
// docs/benchmarks.md, "PNG output").
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

struct spng_ctx;

namespace obscura {

// PNG tEXt chunks: (keyword, text) pairs, both Latin-1 (a keyword is 1 to 79 printable
// characters); written before the image data, so a reader finds them without decoding it.
using PngText = std::vector<std::pair<std::string, std::string>>;

class PngRowEncoder {
public:
    // Encodes into memory (takeBytes() returns the file), or straight into `file` when one is given
    // (open for binary writing; the caller closes it). `what` names the image in errors.
    // Throws std::runtime_error naming `what` (a zero width or height, out of memory), or an
    // IoError with the OS reason when writing `file` fails (a full disk, a file size limit).
    // `text` becomes tEXt chunks (a keyword libspng refuses is a std::runtime_error).
    PngRowEncoder(uint32_t width, uint32_t height, std::string what, std::FILE* file = nullptr, const PngText& text = {});
    ~PngRowEncoder();
    PngRowEncoder(const PngRowEncoder&) = delete;
    PngRowEncoder& operator=(const PngRowEncoder&) = delete;

    // `rows` holds `count` tightly packed rows (width * 4 bytes each), the next ones from the
    // top. The PNG is finished with the last row. Throws past the image's height.
    void writeRows(const uint8_t* rows, uint32_t count);
    bool complete() const { return rowsWritten_ == height_; }
    // The PNG file's bytes, once complete, when encoding into memory (once: they are moved out).
    std::vector<uint8_t> takeBytes();

private:
    [[noreturn]] void fail(const std::string& step, int error) const;
    static int writeToFile(spng_ctx* ctx, void* user, void* data, size_t length);

    std::unique_ptr<spng_ctx, void (*)(spng_ctx*)> ctx_;
    uint32_t width_, height_;
    std::string what_;
    bool toMemory_;
    std::FILE* file_;
    int writeErrno_ = 0; // errno of the file write that failed
    uint32_t rowsWritten_ = 0;
};

} // namespace obscura
