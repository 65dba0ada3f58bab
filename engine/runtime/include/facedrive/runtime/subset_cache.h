#pragma once
/// \file subset_cache.h
/// Factorisations of a system restricted to the features present in a frame, keyed by
/// that set: made on first use, shared between threads, bounded in number (a capture with
/// ever-changing gaps must not grow memory without end). The one cache of the RBF systems
/// and of the biharmonic completion.

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

#include <facedrive/core/result.h>

namespace fd {

template <class Factorisation>
class SubsetCache {
public:
    /// Least recently used entries are dropped beyond this many.
    static constexpr size_t kCapacity = 256;

    /// The factorisation for `present`, from `make()` (a Result<Factorisation>) on a miss.
    /// The pointer stays valid after eviction.
    template <class Make>
    Result<std::shared_ptr<const Factorisation>> get(const std::vector<bool>& present, Make&& make) {
        std::lock_guard<std::mutex> lock(m_mutex);
        if (auto it = m_entries.find(present); it != m_entries.end()) {
            it->second.lastUse = ++m_clock;
            return it->second.value;
        }
        Result<Factorisation> made = make();
        if (!made) return made.error();
        if (m_entries.size() >= kCapacity) {
            auto oldest = m_entries.begin();
            for (auto it = m_entries.begin(); it != m_entries.end(); ++it)
                if (it->second.lastUse < oldest->second.lastUse) oldest = it;
            m_entries.erase(oldest);
        }
        auto value = std::make_shared<const Factorisation>(std::move(made.value()));
        m_entries.emplace(present, Entry{value, ++m_clock});
        return value;
    }

    size_t size() const {
        std::lock_guard<std::mutex> lock(m_mutex);
        return m_entries.size();
    }

private:
    struct Entry {
        std::shared_ptr<const Factorisation> value;
        uint64_t lastUse = 0;
    };
    mutable std::mutex m_mutex;
    std::map<std::vector<bool>, Entry> m_entries;
    uint64_t m_clock = 0;
};

}  // namespace fd
