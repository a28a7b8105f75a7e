#include "tfservo/experiment/Template.h"

#include <tfservo/config/paths.h>
#include <tfservo/experiment/Plots.h>

#include <filesystem>
#include <fstream>
#include <regex>

namespace tfservo::experiment
{
Template::Template(std::string kind, const std::string& folder, const std::string& name)
	: kind_(std::move(kind)), name_(name)
{
	const std::filesystem::path path = config::sharedDataDir() / folder / name;
	std::ifstream in(path, std::ios::binary);
	if (!in)
		throw PlotError(
			kind_ + " " + path.string() + " not found: point TFSERVO_SHARE_DIR at the folder that holds " + folder +
			"/ and ini/");
	std::string text;
	for (std::string line; std::getline(in, line);)
		if (line.rfind("##", 0) != 0) text += line + "\n";
	static const std::regex field("@([A-Z0-9_]+)@");
	auto last = text.cbegin();
	for (std::sregex_iterator m(text.begin(), text.end(), field), end; m != end; ++m)
	{
		parts_.emplace_back(last, (*m)[0].first);
		parts_.push_back((*m)[1].str());
		last = (*m)[0].second;
	}
	parts_.emplace_back(last, text.cend());
}

void Template::requireFields(const std::function<bool(const std::string&)>& has) const
{
	for (std::size_t i = 1; i < parts_.size(); i += 2)
		if (!has(parts_[i])) throw PlotError(kind_ + " " + name_ + ": unknown field @" + parts_[i] + "@");
}

std::string Template::fill(const std::map<std::string, std::string>& fields) const
{
	requireFields([&](const std::string& f) { return fields.count(f) > 0; });
	std::string text;
	for (std::size_t i = 0; i < parts_.size(); ++i) text += i % 2 ? fields.at(parts_[i]) : parts_[i];
	return text;
}

void Template::write(const std::function<void(std::string_view)>& out, const Writers& fields) const
{
	requireFields([&](const std::string& f) { return fields.count(f) > 0; });
	for (std::size_t i = 0; i < parts_.size(); ++i)
		if (i % 2)
			fields.at(parts_[i])();
		else
			out(parts_[i]);
}

}  // namespace tfservo::experiment
