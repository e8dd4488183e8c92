// DdsDomain set-up errors name the config file and Cyclone's return code.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include "daemon/telemetry/dds_domain.h"
#include "daemon/telemetry/topics.h"
#include "tests/daemon/telemetry/dds_test_env.h"

namespace strider::dds {
namespace {

namespace fs = std::filesystem;

// A file in the temp directory, unique to this process, removed at scope exit.
struct TempFile {
  explicit TempFile(const std::string& name, const std::string& text)
      : path(fs::temp_directory_path() / ("strider_dds_" + std::to_string(getpid()) + "_" + name)) {
    std::ofstream(path) << text;
  }
  ~TempFile() { fs::remove(path); }
  fs::path path;
};

// The text of config/dds/loopback.xml.
std::string loopback_text() {
  std::ifstream in(test::loopback_config());
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The loopback config with `from` replaced by `to` (must occur).
std::string edited_loopback(const std::string& from, const std::string& to) {
  std::string xml = loopback_text();
  const std::size_t at = xml.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) xml.replace(at, from.size(), to);
  return xml;
}

// The message of the runtime_error DdsDomain(settings) throws ("" if it does not throw).
std::string domain_error(const DdsSettings& settings) {
  try {
    const DdsDomain domain(settings);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(DdsConfig, LoopbackConfigIsAccepted) {
  const DdsDomain domain(test::loopback_settings());
  EXPECT_GT(domain.participant(), 0);
  EXPECT_EQ(domain.domain_id(), test::test_domain_id());
}

TEST(DdsConfig, UnknownElementIsRejectedNamingTheFile) {
  const TempFile bad("unknown_element.xml",
                     edited_loopback("<AllowMulticast>", "<AllowMultycast>false</AllowMultycast><AllowMulticast>"));
  const std::string what = domain_error({test::test_domain_id(), bad.path.string()});
  EXPECT_NE(what.find(bad.path.string()), std::string::npos) << what;
  EXPECT_NE(what.find("dds_create_domain"), std::string::npos) << what;
  EXPECT_NE(what.find("Error"), std::string::npos) << what;  // dds_strretcode(DDS_RETCODE_ERROR)
}

TEST(DdsConfig, UnknownInterfaceIsRejectedNamingTheFile) {
  const TempFile bad("no_such_if.xml", edited_loopback("name=\"lo\"", "name=\"strider-no-such-if\""));
  const std::string what = domain_error({test::test_domain_id(), bad.path.string()});
  EXPECT_NE(what.find(bad.path.string()), std::string::npos) << what;
}

TEST(DdsConfig, MismatchedTagIsRejectedNamingTheFile) {
  const TempFile bad("mismatched.xml", edited_loopback("</General>", "</Generale>"));
  const std::string what = domain_error({test::test_domain_id(), bad.path.string()});
  EXPECT_NE(what.find(bad.path.string()), std::string::npos) << what;
  EXPECT_NE(what.find("dds_create_domain"), std::string::npos) << what;
}

TEST(DdsConfig, TruncatedFileIsRejectedNamingTheFile) {
  // Cyclone itself accepts a document cut off after <General> (and would then use its default
  // interface); DdsDomain refuses it.
  std::string xml = loopback_text();
  ASSERT_NE(xml.find("<Interfaces>"), std::string::npos);
  xml.resize(xml.find("<Interfaces>"));
  const TempFile bad("truncated.xml", xml);
  const std::string what = domain_error({test::test_domain_id(), bad.path.string()});
  EXPECT_NE(what.find(bad.path.string()), std::string::npos) << what;
  EXPECT_NE(what.find("truncated"), std::string::npos) << what;
}

TEST(DdsConfig, NonXmlFileIsRejectedNamingTheFile) {
  // Cyclone would take this text for a file name; DdsDomain refuses it first.
  const TempFile bad("not_xml.xml", "interfaces: lo\n");
  const std::string what = domain_error({test::test_domain_id(), bad.path.string()});
  EXPECT_NE(what.find(bad.path.string()), std::string::npos) << what;
  EXPECT_NE(what.find("not an XML document"), std::string::npos) << what;
}

TEST(DdsConfig, MissingFileIsRejectedNamingTheFile) {
  const std::string missing = (fs::temp_directory_path() / "strider_dds_does_not_exist.xml").string();
  const std::string what = domain_error({test::test_domain_id(), missing});
  EXPECT_NE(what.find(missing), std::string::npos) << what;
}

TEST(DdsConfig, NegativeDomainIdIsRejected) {
  // -1 would otherwise wrap to DDS_DOMAIN_DEFAULT.
  const std::string what = domain_error({-1, test::loopback_config()});
  EXPECT_NE(what.find("negative"), std::string::npos) << what;
}

TEST(DdsConfig, SecondDomainWithTheSameIdInOneProcessIsRejected) {
  const DdsDomain first(test::loopback_settings());
  const std::string what = domain_error(test::loopback_settings());
  EXPECT_NE(what.find("already exists"), std::string::npos) << what;
}

TEST(DdsConfig, EmptyConfigFileFallsBackToCycloneDdsUri) {
  // With no config_file the environment decides; point it at the loopback file so this test,
  // like all others, stays on loopback.
  ASSERT_EQ(setenv("CYCLONEDDS_URI", ("file://" + test::loopback_config()).c_str(), 1), 0);
  {
    const DdsDomain domain(DdsSettings{test::test_domain_id(), ""});
    CommandReader reader(domain);
    CommandWriter writer(domain);
    EXPECT_TRUE(writer.wait_for_readers(1, 10.0));
  }
  unsetenv("CYCLONEDDS_URI");
}

}  // namespace
}  // namespace strider::dds
