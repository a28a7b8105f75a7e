/// tfservo-run: one visual-servoing experiment from an INI file.

#include <tfservo/apps/RunApp.h>

int main(int argc, char** argv)
{
	return tfservo::apps::guardedMain("tfservo-run", [&] {
		tfservo::apps::RunApp app;
		app.initialize(argc, const_cast<const char**>(argv));
		return app.run();
	});
}
