#include "core/phantom/PhantomKind.h"

#include "core/geometry/Error.h"

#include <gtest/gtest.h>

namespace fm {
namespace {

TEST(PhantomKind, NamesRoundTrip) {
  ASSERT_EQ(allPhantomKinds().size(), 5u);
  for (PhantomKind kind : allPhantomKinds()) EXPECT_EQ(parsePhantomKind(toString(kind)), kind);
  EXPECT_EQ(parsePhantomKind("patella"), PhantomKind::Patella);
  EXPECT_EQ(parsePhantomKind("longbone"), PhantomKind::LongBone);
  EXPECT_EQ(phantomKindNames(), "patella, longbone, touching, condyle, mixed");
}

TEST(PhantomKind, UnknownNameThrowsWithTheValidKinds) {
  try {
    parsePhantomKind("femur");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'femur'"), std::string::npos) << what;
    for (PhantomKind kind : allPhantomKinds())
      EXPECT_NE(what.find(toString(kind)), std::string::npos) << what;
  }
  EXPECT_THROW(parsePhantomKind(""), InputError);
  EXPECT_THROW(parsePhantomKind("Patella"), InputError);  // names are case-sensitive
}

}  // namespace
}  // namespace fm
