#include <facedrive/toolkit/option_words.h>

#include <map>

namespace fd::toolkit {

std::string optionWords(const std::string& option) {
    static const std::map<std::string, std::string> words = {{"labelMap", "label-map"},
                                                             {"captureUnits", "mocap-units"},
                                                             {"neutralFrame", "neutral-frame"},
                                                             {"smoothFrames", "smooth"},
                                                             {"maxGapFrames", "max-gap"},
                                                             {"stabilize", "stabilize"},
                                                             {"resampleHz", "fps"},
                                                             {"maxJump", "max-jump"},
                                                             {"maxDisplacement", "max-displacement"},
                                                             {"strict", "strict"},
                                                             {"landmarks", "landmarks"},
                                                             {"method", "method"},
                                                             {"streamRateHz", "rate"},
                                                             {"backend", "backend"},
                                                             {"units", "units"},
                                                             {"outPath", "out"},
                                                             {"geodesics", "geodesics"},
                                                             {"pbwWeights", "pbw-weights"},
                                                             {"grbfKernel", "grbf-kernel"},
                                                             {"biharmonicLength", "biharmonic-length"},
                                                             {"coarseVertices", "coarse-vertices"},
                                                             {"templatePath", "template"},
                                                             {"clean", "clean"},
                                                             {"spikeMm", "clean-spike"},
                                                             {"jumpMm", "clean-jump"},
                                                             {"fovDegrees", "fov"},
                                                             {"texture", "texture"}};
    const auto at = words.find(option);
    return at == words.end() ? "" : at->second;
}

}  // namespace fd::toolkit
