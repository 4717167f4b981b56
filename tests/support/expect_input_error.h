#pragma once
// Bad-input tests: a call that must refuse its input with an InputError saying what is wrong.
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "util/error.h"

namespace obscura::test {

// Expects call() to throw InputError whose message contains every one of `parts`; `accepted`
// is the failure message when it returns instead. Any other exception escapes and fails the test.
inline void expectInputError(const std::function<void()>& call, const std::vector<std::string>& parts,
                             const std::string& accepted) {
    try {
        call();
        ADD_FAILURE() << accepted;
    } catch (const InputError& e) {
        const std::string message = e.what();
        for (const std::string& part : parts)
            EXPECT_NE(message.find(part), std::string::npos) << "expected \"" << part << "\" in:\n" << message;
    }
}

} // namespace obscura::test
