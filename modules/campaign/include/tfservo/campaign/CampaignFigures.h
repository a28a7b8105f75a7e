#pragma once
/// The figures of a campaign, drawn with gnuplot into DIR/plots/ (PNG and
/// SVG, figures.gp redraws them) through experiment::drawFigures: the
/// success rate of each group with its Wilson interval, the ECDF of the
/// frames to converge, the histogram of the min limit margin, and per grid
/// key swept over three numeric levels or more the success rate against it
/// and the frames to converge at its middle level.

#include <tfservo/campaign/CampaignStatistics.h>

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace tfservo::campaign
{
/// The groups a figure shows at most: beyond, its curves are no longer
/// told apart (and gnuplot takes minutes); the tables have them all.
constexpr std::size_t kFigureGroups = 40;

/// The figures drawn: their names, the groups they show (the first of the
/// statistics' groups), or why gnuplot drew none (`error`). No name and no
/// error: no group has a finished run, nothing to draw.
struct DrawnFigures
{
	std::vector<std::string> names;
	std::size_t groups = 0;
	std::string error;
};

/// Draws the figures of the first kFigureGroups groups into out/plots/.
DrawnFigures drawCampaignFigures(
	const CampaignStatistics& stats, const std::vector<RunSummary>& records, const std::filesystem::path& out);

/// The groups' names in the figures and the runs table: each label
/// (CampaignStatistics' groups) without its section kind, without the keys
/// every group of its section shares, then without the start of the
/// section names that all share.
std::vector<std::string> groupNames(const std::vector<std::string>& labels);

}  // namespace tfservo::campaign
