/// tfservo-urdf-seeds DIR: writes the URDF fuzzer's seeds made to size into
/// DIR (tests/fuzz/run.sh): elements nested at the loader's limit and one
/// level over it, plain and with each piece of markup that hides an end tag
/// (tests/support's urdf_files.h), a wide tree of links and a long chain of
/// fixed joints. Kept to tens of kilobytes: libFuzzer's inputs grow to the
/// largest seed.

#include <tfservo/test/urdf_files.h>

#include <cstdio>
#include <fstream>
#include <string>

int main(int argc, char** argv)
{
	if (argc != 2)
	{
		std::fprintf(stderr, "usage: tfservo-urdf-seeds DIR\n");
		return 2;
	}
	namespace files = tfservo::test::urdf_files;
	const std::string dir = argv[1];
	bool written = true;
	const auto write = [&](const std::string& name, const std::string& text) {
		std::ofstream out(dir + "/" + name + ".urdf", std::ios::binary);
		written = static_cast<bool>(out << text) && written;
	};
	// 1,000 levels in all is the limit (kMaxUrdfXmlDepth); robot is one.
	write("deep-999", files::deepArm(999));
	write("deep-1000", files::deepArm(1000));
	for (const auto& [name, markup] : files::hiddenEndTags()) write("deep-1000-" + name, files::deepArm(1000, markup));
	write("wide-300", files::wideArm(300));
	write("long-300", files::longChain(300));
	if (!written) std::fprintf(stderr, "tfservo-urdf-seeds: cannot write into %s\n", argv[1]);
	return written ? 0 : 1;
}
