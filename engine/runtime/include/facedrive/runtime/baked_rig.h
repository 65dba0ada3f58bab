#pragma once
/// \file baked_rig.h
/// Baked rigs (`.fdrig`, docs/BAKED_RIG.md): a rig's runtime with its rig file's contents
/// and the options of the precompute that made it, in one checksummed little-endian file.
/// Loading one runs none of the precompute: this header and those it includes name no
/// sparse matrix, Cholesky factorisation or geodesic solver.

#include <string>
#include <string_view>

#include <facedrive/core/result.h>
#include <facedrive/runtime/rig_file_contents.h>
#include <facedrive/runtime/rig_runtime.h>

namespace fd {

/// The format version this build writes and reads.
inline constexpr uint32_t kBakedRigVersion = 1;

struct BakedRig {
    RigFile file;  ///< path: the baked file; meshPath: the mesh it was baked from, as recorded
    RigRuntime runtime;
    std::string precompute;  ///< the precompute's options, as text (e.g. "geodesics marching, ...")
};

/// The bytes of a baked rig.
std::string formatBakedRig(const RigFile& file, const RigRuntime& runtime, const std::string& precompute);

/// Writes a baked rig atomically (nothing at `path` on failure).
Result<void> writeBakedRig(const std::string& path, const RigFile& file, const RigRuntime& runtime, const std::string& precompute);

/// Parses a baked rig; `name` names it in errors. Checks the magic number, the version,
/// the checksum, every section's size against the others and every index against its
/// range: a file that passes cannot make an evaluator read out of bounds.
Result<BakedRig> parseBakedRig(std::string_view bytes, const std::string& name);

/// Reads and parses `path`.
Result<BakedRig> readBakedRig(const std::string& path);

/// Whether `bytes` start with the baked rig's magic number.
bool looksLikeBakedRig(std::string_view bytes);

}  // namespace fd
