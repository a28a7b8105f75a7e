#include <tfservo/apps/Campaign.h>

namespace tfservo::apps
{
CampaignResult runCampaign(const CampaignPlan& plan, const CampaignOptions& options)
{
	const SignalStop stop;
	CampaignResult result = plan.run_outputs == RunOutputs::Summary ? runLocalSummary(plan, options, stop)
																	: runLocal(plan, options, stop);
	writeCampaignReports(plan, result, options.out_dir);
	// A signal while the tables are written stops nothing more, but the
	// campaign was still interrupted.
	result.interrupted = stop.requested();
	return result;
}

}  // namespace tfservo::apps
