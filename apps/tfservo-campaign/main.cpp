/// tfservo-campaign: many tfservo experiments in parallel, and their tables.

#include <tfservo/apps/CampaignApp.h>
#include <tfservo/apps/cli.h>

int main(int argc, char** argv)
{
	return tfservo::apps::guardedMain("tfservo-campaign", [&] {
		tfservo::apps::CampaignApp app;
		app.initialize(argc, const_cast<const char**>(argv));
		return app.run();
	});
}
