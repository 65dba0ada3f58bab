#pragma once
// A loaded rig as Python holds it: shared, so Animators and animations keep it alive.
#include <memory>

#include <facedrive/io/rig_loading.h>

namespace fd::python {

struct RigHandle {
    std::shared_ptr<const LoadedRig> loaded;
    const RigRuntime& runtime() const { return loaded->runtime; }
    const RigFile& file() const { return loaded->file; }
};

}  // namespace fd::python
