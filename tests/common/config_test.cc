#include "common/config.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "support/test_dir.h"

namespace mmc {
namespace {

struct Inner {
  double gain = 1.0;
  std::array<double, 3> axis = {0, 0, 1};
  template <class V>
  void Visit(V& v) {
    v("gain", gain, Range{0.0, 10.0}, kUnitless);
    v("axis", axis, Range{-1.0, 1.0}, kUnitless);
  }
};

struct Outer {
  int count = 3;
  bool flag = false;
  std::string mode = "a";
  std::uint64_t seed = 7;
  Inner inner;
  template <class V>
  void Visit(V& v) {
    v("count", count, Range{1, 5}, kCount);
    v("flag", flag);
    v("mode", mode, Choices{"a", "b"});
    v("seed", seed);
    v.Section("inner", inner);
  }
};

// The message of the ConfigError that loading `yaml` raises, or "" if none.
std::string LoadError(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  try {
    YAML::Node n = YAML::Load(yaml);
    ApplyOverrides(n, overrides);
    LoadParams<Outer>(n, "test.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ConfigTest, LoadsEveryFieldAndKeepsDefaults) {
  const Outer o = LoadParams<Outer>(
      YAML::Load("count: 4\nmode: b\nseed: 42\ninner: {gain: 2.5}"), "test.yaml");
  EXPECT_EQ(o.count, 4);
  EXPECT_EQ(o.mode, "b");
  EXPECT_EQ(o.seed, 42u);
  EXPECT_DOUBLE_EQ(o.inner.gain, 2.5);
  EXPECT_FALSE(o.flag);
  EXPECT_DOUBLE_EQ(o.inner.axis[2], 1.0);
}

TEST(ConfigTest, UnknownKeyNamesTheFullPath) {
  const std::string e = LoadError("inner: {gian: 2}");
  EXPECT_NE(e.find("test.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'inner.gian'"), std::string::npos) << e;
}

// libFuzzer found a complex key (`? ...`) ending in a raw yaml-cpp exception
TEST(ConfigTest, AKeyThatIsNoNameIsAnError) {
  EXPECT_EQ(LoadError("? {a: 1}\n: 2\n"), "test.yaml: a key under '(top)' is not a name");
  EXPECT_EQ(LoadError("inner:\n  ? [gain]\n  : 2\n"), "test.yaml: a key under 'inner' is not a name");
}

TEST(ConfigTest, OutOfRangeNamesFieldAndRange) {
  const std::string e = LoadError("inner: {gain: 11}");
  EXPECT_NE(e.find("'inner.gain'"), std::string::npos) << e;
  EXPECT_NE(e.find("[0, 10]"), std::string::npos) << e;
}

TEST(ConfigTest, NanIsRejected) {
  const std::string e = LoadError("inner: {gain: .nan}");
  EXPECT_NE(e.find("'inner.gain' is nan"), std::string::npos) << e;
}

TEST(ConfigTest, WrongTypesAreRejected) {
  EXPECT_NE(LoadError("count: 2.5").find("'count' must be an integer"), std::string::npos);
  EXPECT_NE(LoadError("flag: maybe").find("'flag' must be true or false"), std::string::npos);
  EXPECT_NE(LoadError("inner: {gain: fast}").find("must be a number"), std::string::npos);
  EXPECT_NE(LoadError("inner: {axis: [1, 0]}").find("list of 3 numbers"), std::string::npos);
  EXPECT_NE(LoadError("mode: c").find("allowed values: a, b"), std::string::npos);
  EXPECT_NE(LoadError("seed: -1").find("non-negative integer"), std::string::npos);
  EXPECT_NE(LoadError("inner: 3").find("'inner' must be a map"), std::string::npos);
}

TEST(ConfigTest, OverridesSetNestedFieldsAndUnknownOnesFail) {
  YAML::Node n = YAML::Load("count: 2");
  ApplyOverrides(n, {"inner.gain=3.5", "count=5"});
  const Outer o = LoadParams<Outer>(n, "test.yaml");
  EXPECT_DOUBLE_EQ(o.inner.gain, 3.5);
  EXPECT_EQ(o.count, 5);
  EXPECT_NE(LoadError("", {"inner.gan=1"}).find("unknown key 'inner.gan'"), std::string::npos);
  EXPECT_NE(LoadError("", {"noequals"}).find("expected key.path=value"), std::string::npos);
  EXPECT_NE(LoadError("count: 2", {"count.x=1"}).find("'count' is not a section"), std::string::npos);
}

TEST(ConfigTest, SaveThenLoadRoundTrips) {
  Outer o;
  o.count = 5;
  o.inner.gain = 0.125;
  o.inner.axis = {0.5, -0.5, 0.25};
  const Outer back = LoadParams<Outer>(YAML::Load(YAML::Dump(SaveParams(o))), "saved");
  EXPECT_EQ(back.count, 5);
  EXPECT_EQ(back.inner.axis, o.inner.axis);
  EXPECT_DOUBLE_EQ(back.inner.gain, 0.125);
}

TEST(ConfigTest, CheckParamsRejectsBadStructs) {
  Outer o;
  o.inner.gain = std::nan("");
  EXPECT_THROW(CheckParams(o, "component"), ConfigError);
  o.inner.gain = 1;
  EXPECT_NO_THROW(CheckParams(o, "component"));
}

TEST(ConfigTest, MissingAndMalformedFiles) {
  try {
    LoadYamlFile("/nonexistent/file.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/file.yaml: no such file"), std::string::npos);
  }
  const mmc::testing::TestDir dir;
  const std::string path = dir / "bad.yaml";
  std::ofstream(path) << "a: [1, 2\n";
  try {
    LoadYamlFile(path);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("malformed YAML"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mmc
