// ResourceCache: shared immutable objects built once per key, exclusive objects pooled and
// reused, keys that follow file rewrites, and concurrent callers.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <fstream>
#include <thread>

#include "augplan/resource_cache.hpp"
#include "augplan_test_support.hpp"

using namespace augplan;

TEST_CASE("shared resources are built once per key and handed to every caller", "[core][resources]") {
  ResourceCache cache;
  int made = 0;
  auto make = [&](int v) { return [&made, v] { ++made; return std::make_shared<const int>(v); }; };
  const auto a = cache.shared<int>("test.value", "k1", make(7));
  const auto b = cache.shared<int>("test.value", "k1", make(8));  // same key: the first object
  const auto c = cache.shared<int>("test.value", "k2", make(9));
  CHECK(a.get() == b.get());
  CHECK(*b == 7);
  CHECK(*c == 9);
  CHECK(made == 2);
  CHECK(cache.counts("test.value").builds == 2);
  CHECK(cache.counts("test.value").reuses == 1);
  CHECK(cache.counts("other").builds == 0);
  // A throwing make caches nothing; the next call builds.
  CHECK_THROWS_AS(cache.shared<int>("test.value", "k3", []() -> std::shared_ptr<const int> { throw std::runtime_error("no"); }),
                  std::runtime_error);
  CHECK(*cache.shared<int>("test.value", "k3", make(3)) == 3);
  // One kind holds one type.
  CHECK_THROWS_WITH((cache.shared<double>("test.value", "k1", [] { return std::make_shared<const double>(1.0); })),
                    Catch::Contains("kind 'test.value' holds another type"));
  cache.clear();
  CHECK(*cache.shared<int>("test.value", "k1", make(11)) == 11);
  CHECK(*a == 7);  // handles given out stay valid
}

TEST_CASE("exclusive resources go back to the pool and are reused, concurrent users get their own", "[core][resources]") {
  ResourceCache cache;
  std::atomic<int> made{0};
  auto make = [&] { ++made; return std::make_shared<std::vector<int>>(); };
  const void* first = nullptr;
  {
    auto x = cache.exclusive<std::vector<int>>("test.pool", "k", make);
    first = x.get();
    auto y = cache.exclusive<std::vector<int>>("test.pool", "k", make);  // x is in use: another one
    CHECK(y.get() != first);
    CHECK(made == 2);
  }
  auto z = cache.exclusive<std::vector<int>>("test.pool", "k", make);  // both back: reused
  CHECK(made == 2);
  CHECK(cache.counts("test.pool").reuses == 1);
  z.reset();
  // Four threads at once never share an instance.
  std::atomic<int> clashes{0};
  std::vector<std::thread> ts;
  for (int t = 0; t < 4; ++t)
    ts.emplace_back([&] {
      for (int i = 0; i < 200; ++i) {
        auto v = cache.exclusive<std::vector<int>>("test.pool", "k", make);
        v->push_back(i);
        if (v->back() != i) ++clashes;
        v->pop_back();
      }
    });
  for (auto& t : ts) t.join();
  CHECK(clashes == 0);
  CHECK(made <= 6);
  // A handle outliving its cache is released without touching the cache.
  auto orphan = std::make_unique<ResourceCache>();
  auto h = orphan->exclusive<std::vector<int>>("test.pool", "k", make);
  orphan.reset();
  h->push_back(1);
  h.reset();
}

TEST_CASE("resource keys name every parameter and follow rewritten files", "[core][resources]") {
  const auto dir = test::temp_dir("resource_key");
  const auto file = test::write_file(dir / "world.yaml", "a: 1\n");
  Params p({{"file", ParamValue(file.string())}, {"seed", ParamValue(std::int64_t{3})}});
  Params q({{"file", ParamValue(file.string())}, {"seed", ParamValue(std::int64_t{4})}});
  const std::string k = resource_key(p);
  CHECK(k != resource_key(q));
  CHECK(k == resource_key(p));
  CHECK_THAT(k, Catch::Contains("seed=3"));
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  test::write_file(file, "a: 22\n");  // same path, new content
  CHECK(resource_key(p) != k);
}
