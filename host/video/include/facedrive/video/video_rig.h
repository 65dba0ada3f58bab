#pragma once
/// \file video_rig.h
/// A rig for videos (`facedrive rig --video`, Python's facedrive.rig(video=...)): the 68
/// facial landmarks found on renders of the head (facedrive/video/mesh_landmarks.h) become
/// its features; everything else (units, the basis or a template's, the file) as for a
/// capture's rig (facedrive/io/rig_making.h).

#include <string>

#include <facedrive/core/result.h>
#include <facedrive/io/rig_making.h>
#include <facedrive/video/mesh_landmarks.h>

namespace fd::video {

struct MadeVideoRig {
    MadeRig made;
    MeshLandmarks landmarks;
    std::string videoDescription;  ///< the video's (VideoSource::description)
};

/// Makes and writes the rig of `request` (its capturePath unused) for the video at
/// `videoPath`, which must open; renders on facedrive's own Vulkan device (lavapipe where
/// there is no GPU), the skin coloured by the image at `texturePath` when given
/// (facedrive/video/mesh_colors.h).
Result<MadeVideoRig> makeVideoRig(RigRequest request, const std::string& videoPath, const std::string& texturePath = "", MeshLandmarkOptions options = {});

}  // namespace fd::video
