// The method table (src/methods/registry/method_registry.cpp): what render, accuracy and the
// bench take from it is well formed.
#include <gtest/gtest.h>

#include <set>

#include "core/error.hpp"
#include "methods/method.hpp"
#include "methods/mpa/mpa.hpp"

namespace catoptric {
namespace {

TEST(MethodRegistry, NamesAndOptionNamesAreUniqueAndEveryOptionHasVariants) {
  std::set<std::string> names, options;
  for (const RenderMethod& m : render_methods()) {
    EXPECT_TRUE(names.insert(m.name).second) << m.name;
    EXPECT_NE(m.render, nullptr) << m.name;
    EXPECT_FALSE(m.summary.empty()) << m.name;
    for (const MethodOption& o : m.options) {
      EXPECT_TRUE(options.insert(o.name).second) << m.name << " --" << o.name;
      EXPECT_GE(o.variants.size(), 2u) << m.name << " --" << o.name;
      EXPECT_FALSE(o.help.empty()) << m.name << " --" << o.name;
    }
  }
  EXPECT_EQ(render_methods().front().name, "rt");  // the reference comes first
  EXPECT_EQ(method_options().size(), options.size());
}

TEST(MethodRegistry, AVariantIsItsDefaultUntilChosenAndUnknownOnesAreInputErrors) {
  RenderRequest req;
  EXPECT_EQ(req.variant(kMpaOrder), "exact");
  req.variants["order"] = "thesis";
  EXPECT_EQ(req.variant(kMpaOrder), "thesis");
  req.variants["order"] = "seed";
  EXPECT_THROW(req.variant(kMpaOrder), InputError);
}

}  // namespace
}  // namespace catoptric
