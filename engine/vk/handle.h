#pragma once
// A move-only owner for one Vulkan handle. The destroy function is captured at creation,
// so every object is released on every path, error paths included, and validation stays
// clean on exit.
#include <functional>
#include <utility>

namespace obscura {

template <typename T> class Unique {
public:
    Unique() = default;
    Unique(T handle, std::function<void(T)> destroy) : handle_(handle), destroy_(std::move(destroy)) {}
    Unique(const Unique&) = delete;
    Unique& operator=(const Unique&) = delete;
    Unique(Unique&& other) noexcept { *this = std::move(other); }
    Unique& operator=(Unique&& other) noexcept {
        if (this != &other) {
            reset();
            handle_ = std::exchange(other.handle_, T{});
            destroy_ = std::move(other.destroy_);
        }
        return *this;
    }
    ~Unique() { reset(); }

    void reset() {
        if (handle_ && destroy_) destroy_(handle_);
        handle_ = T{};
    }
    T get() const { return handle_; }
    operator T() const { return handle_; }
    explicit operator bool() const { return handle_ != T{}; }

private:
    T handle_{};
    std::function<void(T)> destroy_;
};

} // namespace obscura
