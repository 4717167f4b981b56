#include "image/png_encoder.h"

#include <cerrno>
#include <algorithm>
#include <cstdlib>
#include <stdexcept>

#include <spng.h>
#include <zlib.h>

#include "util/error.h"

namespace obscura {

namespace {

// libspng takes tEXt as C structs pointing at the caller's strings (it copies them).
std::vector<spng_text> textChunks(const PngText& text) {
    std::vector<spng_text> chunks(text.size());
    for (size_t i = 0; i < text.size(); ++i) {
        const std::string& keyword = text[i].first;
        if (keyword.empty() || keyword.size() >= sizeof chunks[i].keyword)
            throw std::runtime_error("PNG text keyword \"" + keyword + "\": 1 to 79 characters");
        std::copy(keyword.begin(), keyword.end(), chunks[i].keyword);
        chunks[i].type = SPNG_TEXT;
        chunks[i].length = text[i].second.size();
        chunks[i].text = const_cast<char*>(text[i].second.c_str());
    }
    return chunks;
}

} // namespace

PngRowEncoder::PngRowEncoder(uint32_t width, uint32_t height, std::string what, std::FILE* file, const PngText& text)
    : ctx_(spng_ctx_new(SPNG_CTX_ENCODER), spng_ctx_free), width_(width), height_(height), what_(std::move(what)),
      toMemory_(file == nullptr), file_(file) {
    if (!ctx_) throw std::runtime_error("cannot write PNG " + what_ + ": out of memory");
    auto check = [&](int error, const char* step) {
        if (error) fail(step, error);
    };
    if (toMemory_)
        check(spng_set_option(ctx_.get(), SPNG_ENCODE_TO_BUFFER, 1), "buffer");
    else
        check(spng_set_png_stream(ctx_.get(), &PngRowEncoder::writeToFile, this), "file");
    // On rendered frames (large even areas) no filter at level 1 is both the fastest and the
    // smallest of the filter choices.
    check(spng_set_option(ctx_.get(), SPNG_IMG_COMPRESSION_LEVEL, 1), "compression level");
    check(spng_set_option(ctx_.get(), SPNG_IMG_COMPRESSION_STRATEGY, Z_DEFAULT_STRATEGY), "compression strategy");
    check(spng_set_option(ctx_.get(), SPNG_FILTER_CHOICE, SPNG_FILTER_CHOICE_NONE), "filter choice");
    spng_ihdr ihdr{};
    ihdr.width = width;
    ihdr.height = height;
    ihdr.bit_depth = 8;
    ihdr.color_type = SPNG_COLOR_TYPE_TRUECOLOR_ALPHA;
    check(spng_set_ihdr(ctx_.get(), &ihdr), "header");
    if (!text.empty()) {
        std::vector<spng_text> chunks = textChunks(text);
        check(spng_set_text(ctx_.get(), chunks.data(), uint32_t(chunks.size())), "text chunks");
    }
    check(spng_encode_image(ctx_.get(), nullptr, 0, SPNG_FMT_PNG, SPNG_ENCODE_PROGRESSIVE | SPNG_ENCODE_FINALIZE), "start");
}

PngRowEncoder::~PngRowEncoder() = default;

// libspng's own file writer keeps no errno; this one does, so a full disk is told as one.
int PngRowEncoder::writeToFile(spng_ctx*, void* user, void* data, size_t length) {
    auto* self = static_cast<PngRowEncoder*>(user);
    if (std::fwrite(data, 1, length, self->file_) == length) return 0;
    self->writeErrno_ = errno ? errno : EIO;
    return SPNG_IO_ERROR;
}

void PngRowEncoder::fail(const std::string& step, int error) const {
    if (writeErrno_) throw ioError("write PNG", what_, writeErrno_);
    throw std::runtime_error("cannot write PNG " + what_ + ": " + step + ": " + spng_strerror(error));
}

void PngRowEncoder::writeRows(const uint8_t* rows, uint32_t count) {
    if (count > height_ - rowsWritten_)
        throw std::runtime_error("cannot write PNG " + what_ + ": " + std::to_string(rowsWritten_ + count) +
                                 " rows for an image of " + std::to_string(height_));
    const size_t rowBytes = size_t(width_) * 4;
    for (uint32_t i = 0; i < count; ++i) {
        const int error = spng_encode_row(ctx_.get(), rows + i * rowBytes, rowBytes);
        ++rowsWritten_;
        // The last row finishes the PNG and answers SPNG_EOI.
        if (error && !(error == SPNG_EOI && complete())) fail("row " + std::to_string(rowsWritten_ - 1), error);
    }
}

std::vector<uint8_t> PngRowEncoder::takeBytes() {
    if (!toMemory_ || !complete())
        throw std::runtime_error("cannot write PNG " + what_ + ": " +
                                 (toMemory_ ? std::to_string(rowsWritten_) + " of " + std::to_string(height_) + " rows written"
                                            : std::string("encoded into a file, not memory")));
    size_t size = 0;
    int error = 0;
    std::unique_ptr<void, decltype(&std::free)> buffer(spng_get_png_buffer(ctx_.get(), &size, &error), std::free);
    if (error) fail("buffer", error);
    const auto* data = static_cast<const uint8_t*>(buffer.get());
    return std::vector<uint8_t>(data, data + size);
}

} // namespace obscura
