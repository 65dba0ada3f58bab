// The bounded cache of per-missing-set factorisations.
#include <facedrive/runtime/subset_cache.h>

#include <gtest/gtest.h>

namespace fd {
namespace {

TEST(SubsetCache, MakesOnceAndEvictsTheLeastRecentlyUsed) {
    SubsetCache<int> cache;
    int made = 0;
    auto key = [](size_t k) {
        std::vector<bool> present(12);
        for (size_t b = 0; b < present.size(); ++b) present[b] = (k >> b) & 1;
        return present;
    };
    auto make = [&](int value) {
        return [&made, value]() -> Result<int> {
            ++made;
            return value;
        };
    };
    auto first = cache.get(key(0), make(100));
    ASSERT_TRUE(first.ok());
    EXPECT_EQ(**first, 100);
    EXPECT_EQ(**cache.get(key(0), make(-1)), 100);  // a hit: not made again
    EXPECT_EQ(made, 1);
    for (size_t k = 1; k < SubsetCache<int>::kCapacity + 10; ++k) {
        ASSERT_TRUE(cache.get(key(k), make(static_cast<int>(k))).ok());
        ASSERT_TRUE(cache.get(key(0), make(-1)).ok());  // key 0 stays in use
    }
    EXPECT_EQ(cache.size(), SubsetCache<int>::kCapacity);
    EXPECT_EQ(**cache.get(key(0), make(-1)), 100);  // never evicted
    EXPECT_EQ(**first, 100);                        // and a held pointer outlives any eviction
    const int before = made;
    EXPECT_EQ(**cache.get(key(1), make(1)), 1);  // the oldest was dropped: made again
    EXPECT_EQ(made, before + 1);
}

TEST(SubsetCache, AFailedMakeIsReportedAndNotCached) {
    SubsetCache<int> cache;
    auto failed = cache.get({true, false}, []() -> Result<int> { return makeError(ErrorCode::Singular, "singular"); });
    ASSERT_FALSE(failed.ok());
    EXPECT_EQ(failed.error().code, ErrorCode::Singular);
    EXPECT_EQ(cache.size(), 0u);
}

}  // namespace
}  // namespace fd
