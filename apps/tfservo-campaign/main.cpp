/// tfservo-campaign: many tfservo experiments in parallel, and their tables.

#include <tfservo/apps/CampaignApp.h>
#include <tfservo/apps/RunApp.h>
#include <tfservo/config/ConfigError.h>

#include <iostream>

int main(int argc, char** argv)
{
	try
	{
		tfservo::apps::CampaignApp app;
		app.initialize(argc, const_cast<const char**>(argv));
		return app.run();
	}
	catch (const tfservo::apps::ExitRequest& e)
	{
		return e.code;
	}
	catch (const tfservo::config::ConfigError& e)
	{
		std::cerr << "tfservo-campaign: " << e.what() << "\n";
		return 2;
	}
	catch (const std::exception& e)
	{
		std::cerr << "tfservo-campaign: error: " << e.what() << "\n";
		return 1;
	}
}
