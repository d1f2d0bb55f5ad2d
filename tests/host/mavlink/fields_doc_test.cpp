// docs/mavlink.md's field table is SentFields(), and SentFields() names every
// field of each message we send, in the order of the generated definitions
// (pymavlink's common.xml), none missing, none made up.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "mavlink/common/mavlink.h"  // generated (host/mavlink/CMakeLists.txt)
#include "markdown_table.h"  // tests/host/rows
#include "vlp/mavlink/sent_fields.h"

namespace vlp::mavlink {
namespace {

TEST(MavlinkDoc, FieldTableIsTheCodes) {
  const auto table = test_docs::MarkdownTable(VLP_SOURCE_DIR "/docs/mavlink.md", "## Fields");
  ASSERT_FALSE(table.empty());
  EXPECT_EQ(table[0], (std::vector<std::string>{"message", "field", "unit", "value"}));
  ASSERT_EQ(table.size() - 1, SentFields().size());
  for (size_t i = 0; i < SentFields().size(); ++i) {
    const SentField& f = SentFields()[i];
    EXPECT_EQ(table[i + 1], (std::vector<std::string>{f.message, f.field, f.unit, f.value}))
        << "docs/mavlink.md field row " << i + 1;
  }
}

TEST(MavlinkDoc, FieldsAreTheMessageDefinitions) {
  const mavlink_message_info_t messages[] = {MAVLINK_MESSAGE_INFO_ODOMETRY, MAVLINK_MESSAGE_INFO_VISION_POSITION_ESTIMATE,
                                             MAVLINK_MESSAGE_INFO_HEARTBEAT, MAVLINK_MESSAGE_INFO_TIMESYNC};
  std::vector<std::string> want, have;
  for (const mavlink_message_info_t& m : messages)
    for (unsigned k = 0; k < m.num_fields; ++k) want.push_back(std::string(m.name) + "." + m.fields[k].name);
  for (const SentField& f : SentFields()) have.push_back(std::string(f.message) + "." + f.field);
  EXPECT_EQ(have, want);
}

}  // namespace
}  // namespace vlp::mavlink
