#include "errors.h"

#include <algorithm>

#include <facedrive/toolkit/option_words.h>

namespace fd::python {

std::string keywordOf(const std::string& option) {
    std::string keyword = toolkit::optionWords(option);
    std::replace(keyword.begin(), keyword.end(), '-', '_');
    return keyword;
}

void raise(const Error& error) {
    const std::string keyword = keywordOf(error.option);
    throw FacedriveError(keyword.empty() ? error.message : keyword + ": " + error.message);
}

}  // namespace fd::python
