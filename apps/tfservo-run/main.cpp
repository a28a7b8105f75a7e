/// tfservo-run: one visual-servoing experiment from an INI file.

#include <tfservo/apps/RunApp.h>
#include <tfservo/config/ConfigError.h>

#include <iostream>

int main(int argc, char** argv)
{
	try
	{
		tfservo::apps::RunApp app;
		app.initialize(argc, const_cast<const char**>(argv));
		return app.run();
	}
	catch (const tfservo::config::ConfigError& e)
	{
		std::cerr << "tfservo-run: " << e.what() << "\n";
		return 2;
	}
	catch (const tfservo::apps::ExitRequest& e)
	{
		return e.code;
	}
	catch (const std::exception& e)
	{
		std::cerr << "tfservo-run: error: " << e.what() << "\n";
		return 1;
	}
}
