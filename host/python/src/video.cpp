// Videos: their facial landmarks tracked, as `facedrive track` does.
#include <pybind11/stl.h>

#include <facedrive/video/video_capture.h>
#include "bindings.h"
#include "buffers.h"
#include "errors.h"

namespace fd::python {
namespace {

/// A video's landmarks (tracked) or a landmark file's, written to `out` when given.
py::dict track(const std::string& video, const std::string& out, double fov, double fps) {
    video::TrackingOptions options;
    options.fovDegrees = fov, options.folderRateHz = fps;
    video::TrackingReport report;
    Result<LandmarkTrack> tracked = [&] {
        py::gil_scoped_release release;
        auto t = video::readLandmarks(video, options, &report);
        if (t && fov > 0) t->fovDegrees = fov;
        if (t && !out.empty())
            if (auto written = writeLandmarkCsv(*t, out); !written) return Result<LandmarkTrack>(written.error());
        return t;
    }();
    const LandmarkTrack t = unwrap(std::move(tracked));
    std::vector<double> points(t.points.size());
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(points.data(), t.points.rows(), t.points.cols()) = t.points;
    py::dict d;
    d["labels"] = t.labels;
    d["points"] = Buffer(std::move(points), {t.frameCount(), t.pointCount(), 2});
    d["times"] = t.times;
    d["width"] = t.width, d["height"] = t.height;
    d["rate_hz"] = t.rateHz;
    d["fov_degrees"] = t.fovDegrees;
    d["frames_without_face"] = t.framesWithoutFace();
    d["seconds"] = report.seconds;
    return d;
}

}  // namespace

void bindVideo(py::module_& m) {
    m.def("track", &track, py::arg("video"), py::arg("out") = "", py::arg("fov") = 0.0, py::arg("fps") = 0.0,
          "A video's 68 facial landmarks per frame (dlib), or a landmark file's, as `facedrive track` writes them");
    m.def("is_video", &video::isVideoCapture, py::arg("path"), "Whether the path is a video (a file, or a folder of frames) or a landmark file, not markers");
}

}  // namespace fd::python
