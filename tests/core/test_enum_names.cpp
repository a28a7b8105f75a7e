/// Every enum's {value, name} table: names unique, each value named once,
/// and fromString(toString(v)) == v, so a saved configuration reloads.

#include <tfservo/campaign/RandomStarts.h>
#include <tfservo/experiment/Experiment.h>

#include <gtest/gtest.h>

#include <set>
#include <string>

using namespace tfservo;

namespace
{
template <class E>
void expectBijective(int enumerator_count)
{
	std::set<std::string> names;
	std::set<int> values;
	for (const auto& entry : enumNames(E{}))
	{
		EXPECT_TRUE(names.insert(entry.name).second) << "duplicate name " << entry.name;
		EXPECT_TRUE(values.insert(static_cast<int>(entry.value)).second) << entry.name;
		EXPECT_EQ(fromString<E>(toString(entry.value)), entry.value) << entry.name;
	}
	// The enumerators are 0 .. n-1: every one of them is in the table.
	EXPECT_EQ(static_cast<int>(values.size()), enumerator_count);
	for (int v = 0; v < enumerator_count; ++v) EXPECT_STRNE(toString(static_cast<E>(v)), "?") << v;
	EXPECT_FALSE(fromString<E>("no such word").has_value());
}
}  // namespace

TEST(EnumNames, EveryTableIsABijection)
{
	expectBijective<robot::JointLimitPolicy>(2);
	expectBijective<robot::ServoModel>(2);
	expectBijective<control::InteractionMode>(3);
	expectBijective<control::DepthSource>(2);
	expectBijective<control::GainMode>(2);
	expectBijective<control::TargetMotion>(2);
	expectBijective<control::JointCost>(4);
	expectBijective<control::VelocityTerm>(2);
	expectBijective<control::Projection>(2);
	expectBijective<control::LimitMode>(3);
	expectBijective<control::MareyVariant>(3);
	expectBijective<campaign::StartKind>(3);
	expectBijective<vision::TargetType>(3);
	expectBijective<vision::PoseFrame>(2);
	expectBijective<vision::Background>(2);
	expectBijective<vision::FeatureSource>(2);
	expectBijective<record::ImageStorage>(3);
	expectBijective<RunStatus>(8);
}

TEST(EnumNames, TheSecondaryWordsNameEachCostOrVelocityTermOnce)
{
	using control::JointCost;
	using control::JointLimitAvoidance;
	using control::VelocityTerm;
	std::set<std::string> names;
	std::set<std::pair<int, int>> values;
	for (const auto& entry : enumNames(JointLimitAvoidance{}))
	{
		EXPECT_TRUE(names.insert(entry.name).second) << "duplicate name " << entry.name;
		EXPECT_TRUE(values.insert({static_cast<int>(entry.value.cost), static_cast<int>(entry.value.term)}).second)
			<< entry.name;
		EXPECT_TRUE(fromString<JointLimitAvoidance>(toString(entry.value)) == entry.value) << entry.name;
	}
	// Every cost alone, the cost's own word; the velocity term with no cost,
	// its own; no word for both at once.
	for (const auto& cost : enumNames(JointCost{})) EXPECT_STREQ(toString(JointLimitAvoidance{cost.value}), cost.name);
	EXPECT_STREQ(toString(JointLimitAvoidance{JointCost::None, VelocityTerm::Marey}), "marey");
	EXPECT_STREQ(toString(JointLimitAvoidance{JointCost::Thresholds, VelocityTerm::Marey}), "?");
	EXPECT_EQ(values.size(), 5u);
}

TEST(EnumNames, ChoicesListTheWordsInTableOrder)
{
	EXPECT_EQ(enumChoices<record::ImageStorage>(), "inline | external | none");
	EXPECT_EQ(enumChoices<control::JointLimitAvoidance>(), "none | position | velocity | thresholds | marey");
	EXPECT_STREQ(toString(RunStatus::JointLimit), "joint_limit");
	// The campaign's own two, as campaign.csv has always written them.
	EXPECT_STREQ(toString(RunStatus::Error), "error");
	EXPECT_STREQ(toString(RunStatus::NotRun), "not_run");
	EXPECT_EQ(fromString<RunStatus>("not_run"), RunStatus::NotRun);
	EXPECT_EQ(fromString<RunStatus>("error"), RunStatus::Error);
	EXPECT_EQ(fromString<vision::PoseFrame>("camera_init"), vision::PoseFrame::CameraInit);
}
