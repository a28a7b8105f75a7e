#pragma once
/// tfservo-campaign as a class, in the mrpt::apps style:
///   tfservo-campaign CAMPAIGN.ini [--out DIR] [-j N] [--resume] [--quiet]
/// initialize() parses the command line and the whole campaign (nothing
/// runs before it succeeds); run() runs it.

#include <mrpt/system/COutputLogger.h>
#include <tfservo/apps/Campaign.h>

#include <optional>

namespace tfservo::apps
{
class CampaignApp : public mrpt::system::COutputLogger
{
   public:
	CampaignApp();
	/// Throws config::ConfigError (exit code 2) and ExitRequest.
	void initialize(int argc, const char** argv);
	/// 0 when every run was attempted, 130 when stopped by a signal.
	int run();

   private:
	std::optional<CampaignPlan> plan_;
	CampaignOptions options_;
};

}  // namespace tfservo::apps
