#include "errors.h"

#include <map>

namespace fd::python {

std::string keywordOf(const std::string& option) {
    static const std::map<std::string, std::string> keywords = {{"labelMap", "label_map"},
                                                                {"captureUnits", "mocap_units"},
                                                                {"neutralFrame", "neutral_frame"},
                                                                {"smoothFrames", "smooth"},
                                                                {"maxGapFrames", "max_gap"},
                                                                {"stabilize", "stabilize"},
                                                                {"resampleHz", "fps"},
                                                                {"maxJump", "max_jump"},
                                                                {"maxDisplacement", "max_displacement"},
                                                                {"strict", "strict"},
                                                                {"landmarks", "landmarks"},
                                                                {"method", "method"},
                                                                {"backend", "backend"},
                                                                {"units", "units"},
                                                                {"outPath", "out"},
                                                                {"geodesics", "geodesics"},
                                                                {"pbwWeights", "pbw_weights"},
                                                                {"grbfKernel", "grbf_kernel"},
                                                                {"biharmonicLength", "biharmonic_length"},
                                                                {"templatePath", "template"}};
    const auto at = keywords.find(option);
    return at == keywords.end() ? "" : at->second;
}

void raise(const Error& error) {
    const std::string keyword = keywordOf(error.option);
    throw FacedriveError(keyword.empty() ? error.message : keyword + ": " + error.message);
}

}  // namespace fd::python
