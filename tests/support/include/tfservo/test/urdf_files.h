#pragma once
/// URDF text made to size: long chains of fixed joints, elements nested deep
/// (with markup that hides end tags from a naive count), wide trees of links;
/// for the loader's tests, its benchmark and the URDF fuzzer's seeds
/// (tests/fuzz/urdf_seeds.cpp). Header only, standard library only: the fuzz
/// project, a clang build of its own, includes it too.

#include <string>
#include <utility>
#include <vector>

namespace tfservo::test::urdf_files
{
/// One moving joint: revolute about z, limits +-1 rad, 1 rad/s, 1 N m.
inline std::string revolute(const std::string& name, const std::string& parent, const std::string& child)
{
	return "<link name=\"" + child + "\"/><joint name=\"" + name + "\" type=\"revolute\"><parent link=\"" + parent +
		   "\"/><child link=\"" + child +
		   "\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" velocity=\"1\" effort=\"1\"/></joint>\n";
}

/// A serial arm from base_link to camera_link: `fixed` fixed joints, each
/// 1e-5 m along x (x in metres: fixed * 1e-5 in all), then `moving`
/// revolute joints m1..mN (links l1..lN), camera_link fixed to the last.
inline std::string longChain(int fixed, int moving = 6)
{
	std::string text = "<robot name=\"long\">\n<link name=\"base_link\"/>\n";
	text.reserve(static_cast<std::size_t>(fixed) * 110 + 2000);
	std::string parent = "base_link";
	for (int i = 1; i <= fixed; ++i)
	{
		const std::string link = "f" + std::to_string(i);
		text += "<link name=\"" + link + "\"/><joint name=\"j" + link + "\" type=\"fixed\"><parent link=\"" + parent +
				"\"/><child link=\"" + link + "\"/><origin xyz=\"1e-5 0 0\"/></joint>\n";
		parent = link;
	}
	for (int i = 1; i <= moving; ++i)
	{
		const std::string link = "l" + std::to_string(i);
		text += revolute("m" + std::to_string(i), parent, link);
		parent = link;
	}
	text += "<link name=\"camera_link\"/><joint name=\"camera_joint\" type=\"fixed\"><parent link=\"" + parent +
			"\"/><child link=\"camera_link\"/></joint>\n</robot>\n";
	return text;
}

/// longChain(0) whose <robot> also holds `depth` nested <a> elements (as a
/// file's plugin blocks nest): depth + 1 levels in all. `inside` is written
/// in each <a> before the next one opens.
inline std::string deepArm(int depth, const std::string& inside = "")
{
	std::string text = longChain(0);
	std::string nest;
	for (int i = 0; i < depth; ++i) nest += "<a>" + inside;
	for (int i = 0; i < depth; ++i) nest += "</a>";
	return text.insert(text.rfind("</robot>"), nest + "\n");
}

/// longChain(0) with `extra` more links fixed to base_link beside the chain.
inline std::string wideArm(int extra)
{
	std::string text = longChain(0), more;
	for (int i = 1; i <= extra; ++i)
	{
		const std::string link = "w" + std::to_string(i);
		more += "<link name=\"" + link + "\"/><joint name=\"j" + link +
				"\" type=\"fixed\"><parent link=\"base_link\"/><child link=\"" + link + "\"/></joint>\n";
	}
	return text.insert(text.rfind("</robot>"), more);
}

/// Markup holding a "</a>" that the XML parser under urdfdom (TinyXML 2.6)
/// reads as no end tag, by name: a scan that counted it would let a
/// document nest deeper than it measured.
inline const std::vector<std::pair<std::string, std::string>>& hiddenEndTags()
{
	static const std::vector<std::pair<std::string, std::string>> markup{
		{"comment", "<!-- </a> -->"},	  {"cdata", "<![CDATA[ </a> ]]>"},
		{"attribute", "<b x=\"</a>\"/>"}, {"single_quoted", "<b x='\"</a>'/>"},
		{"hex_entity", "&#x</a>x1;"},  // read back from the ';' to the nearest 'x'
		{"decimal_entity", "&#</a>#9;"},  {"doctype", "<!x </a>"},	// an unknown node ends at the first '>'
		{"instruction", "<?pi </a>"},	  {"declaration", "<?xml version=\"</a>\"?>"}};
	return markup;
}

}  // namespace tfservo::test::urdf_files
