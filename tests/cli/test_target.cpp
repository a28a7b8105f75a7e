/// tfservo-target end to end: the SVG parses (xmllint), and rasterized by
/// independent renderers (librsvg's rsvg-convert for the SVG, poppler's
/// pdftoppm for the PDF) at a known resolution its tag decodes back with
/// libapriltag to the id asked for, with its black border the physical size
/// asked for; the PDF's page is the paper size (pdfinfo); the stripe is as
/// wide as [target] line_width_m. Bad options: exit 2, one line, no file.

#include <tfservo/test/scratch.h>

#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

namespace
{
using namespace tfservo;
using test::quote;
using test::shell;

constexpr double kInch = 0.0254;

/// tfservo-target with `args`, run in a fresh folder; returns that folder.
test::fs::path target(const std::string& name, const std::string& args)
{
	const test::fs::path dir = test::scratch("target_" + name);
	test::fs::create_directories(dir);
	const auto r = shell("cd " + quote(dir.string()) + " && " + TFSERVO_TARGET_EXE + " " + args + " -o " + name);
	EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.err;
	EXPECT_EQ(r.out, name + ".svg\n" + name + ".pdf\n");
	return dir;
}

/// The image at `png`, grey.
cv::Mat grey(const test::fs::path& png)
{
	cv::Mat image = cv::imread(png.string(), cv::IMREAD_GRAYSCALE);
	EXPECT_FALSE(image.empty()) << png;
	return image;
}

struct Decoded
{
	int count = 0, id = -1, hamming = -1;
	double side_px = 0;	 ///< mean side of the detected quad: the black border
};

Decoded decode(const cv::Mat& image)
{
	apriltag_family_t* family = tag36h11_create();
	apriltag_detector_t* detector = apriltag_detector_create();
	apriltag_detector_add_family(detector, family);
	detector->quad_decimate = 1;
	image_u8_t im = {
		image.cols, image.rows, static_cast<int32_t>(image.step[0]), const_cast<uint8_t*>(image.ptr<uint8_t>())};
	zarray_t* detections = apriltag_detector_detect(detector, &im);
	Decoded d;
	d.count = zarray_size(detections);
	if (d.count > 0)
	{
		apriltag_detection_t* det;
		zarray_get(detections, 0, &det);
		d.id = det->id;
		d.hamming = det->hamming;
		for (int i = 0; i < 4; ++i)
			d.side_px +=
				0.25 * std::hypot(det->p[i][0] - det->p[(i + 1) % 4][0], det->p[i][1] - det->p[(i + 1) % 4][1]);
	}
	apriltag_detections_destroy(detections);
	apriltag_detector_destroy(detector);
	tag36h11_destroy(family);
	return d;
}

/// The SVG rasterized by rsvg-convert at `dpi`.
cv::Mat rasterSvg(const test::fs::path& svg, int dpi)
{
	const auto png = test::fs::path(svg).replace_extension(".svg.png");
	const auto r = shell(
		"rsvg-convert -d " + std::to_string(dpi) + " -p " + std::to_string(dpi) + " -o " + quote(png.string()) + " " +
		quote(svg.string()));
	EXPECT_EQ(r.exit_code, 0) << r.err;
	return grey(png);
}

/// The PDF's page rasterized by pdftoppm at `dpi`.
cv::Mat rasterPdf(const test::fs::path& pdf, int dpi)
{
	const auto stem = test::fs::path(pdf).replace_extension(".pdf");
	const auto r = shell(
		"pdftoppm -r " + std::to_string(dpi) + " -gray -png -singlefile " + quote(pdf.string()) + " " +
		quote(stem.string()));
	EXPECT_EQ(r.exit_code, 0) << r.err;
	return grey(stem.string() + ".png");
}

/// pdfinfo's page size, in points.
std::pair<double, double> pdfPageSize(const test::fs::path& pdf)
{
	const auto r = shell("pdfinfo " + quote(pdf.string()));
	EXPECT_EQ(r.exit_code, 0) << r.err;
	double w = 0, h = 0;
	const auto at = r.out.find("Page size:");
	EXPECT_NE(at, std::string::npos) << r.out;
	if (at != std::string::npos) std::sscanf(r.out.c_str() + at, "Page size: %lf x %lf", &w, &h);
	return {w, h};
}

void expectSvgParses(const test::fs::path& svg)
{
	const auto r = shell("xmllint --noout " + quote(svg.string()));
	EXPECT_EQ(r.exit_code, 0) << r.err;
}

/// The longest run of dark pixels along row or column `index`: its first
/// pixel and its length.
std::pair<int, int> longestDarkRun(const cv::Mat& image, bool column, int index)
{
	std::pair<int, int> best{0, 0};
	int run = 0;
	const int n = column ? image.rows : image.cols;
	for (int i = 0; i < n; ++i)
	{
		const uint8_t v = column ? image.at<uint8_t>(i, index) : image.at<uint8_t>(index, i);
		run = v < 128 ? run + 1 : 0;
		if (run > best.second) best = {i + 1 - run, run};
	}
	return best;
}
}  // namespace

TEST(Target, TagsDecodeBackAtTheirPhysicalSize)
{
	// The first, an inner and the last id of tag36h11 (587 codes).
	for (const int id : {0, 42, 586})
	{
		const std::string name = "tag" + std::to_string(id);
		const auto dir = target(name, "--id " + std::to_string(id) + " --size-m 0.08");
		expectSvgParses(dir / (name + ".svg"));
		const int dpi = 200;
		const double side_px = 0.08 / kInch * dpi;	// 629.9 px
		for (const cv::Mat& image : {rasterSvg(dir / (name + ".svg"), dpi), rasterPdf(dir / (name + ".pdf"), dpi)})
		{
			// An A4 page at 200 dpi.
			EXPECT_NEAR(image.cols, 0.210 / kInch * dpi, 1) << id;
			EXPECT_NEAR(image.rows, 0.297 / kInch * dpi, 1) << id;
			const Decoded d = decode(image);
			EXPECT_EQ(d.count, 1) << id;
			EXPECT_EQ(d.id, id);
			EXPECT_EQ(d.hamming, 0) << id;
			EXPECT_NEAR(d.side_px, side_px, 1.0) << id;
		}
		// A4 in points: 210 mm x 297 mm at 72 points per inch.
		const auto [w, h] = pdfPageSize(dir / (name + ".pdf"));
		EXPECT_NEAR(w, 0.210 / kInch * 72, 0.01);
		EXPECT_NEAR(h, 0.297 / kInch * 72, 0.01);
	}
}

TEST(Target, SmallTagOnAPageOfItsOwnSize)
{
	const auto dir = target("small", "--id 5 --size-m 0.035 --page fit");
	const int dpi = 300;
	const Decoded d = decode(rasterPdf(dir / "small.pdf", dpi));
	EXPECT_EQ(d.id, 5);
	EXPECT_NEAR(d.side_px, 0.035 / kInch * dpi, 1.0);
	// The page holds the 100 mm scale bar and 10 mm margins, no more than
	// 150 mm wide.
	const auto [w, h] = pdfPageSize(dir / "small.pdf");
	EXPECT_GT(w, 0.120 / kInch * 72);
	EXPECT_LT(w, 0.150 / kInch * 72);
	EXPECT_GT(h, 0.035 / kInch * 72);
	const auto [letter_w, letter_h] = pdfPageSize(target("letter", "--id 5 --page letter") / "letter.pdf");
	EXPECT_NEAR(letter_w, 8.5 * 72, 0.01);
	EXPECT_NEAR(letter_h, 11 * 72, 0.01);
}

TEST(Target, FromAnExperimentsTargetSection)
{
	// table1_thresholds.ini: [target] tag36h11 id 0, size_m 0.08.
	const auto tag = target("table1", "--from " + quote(test::paperIni("table1_thresholds")));
	const int dpi = 150;
	const Decoded d = decode(rasterSvg(tag / "table1.svg", dpi));
	EXPECT_EQ(d.id, 0);
	EXPECT_NEAR(d.side_px, 0.08 / kInch * dpi, 1.0);
	// The options override the file's keys.
	EXPECT_EQ(
		decode(rasterSvg(
				   target("table1_id9", "--from " + quote(test::paperIni("table1_thresholds")) + " --id 9") /
					   "table1_id9.svg",
				   dpi))
			.id,
		9);

	// line_thresholds.ini: a stripe, line_width_m = 0.01; a shipped INI by its
	// path under ini/, as tfservo-run finds it.
	const auto line = target("line", "--from paper/line_thresholds.ini --line-length-m 0.15");
	expectSvgParses(line / "line.svg");
	for (const cv::Mat& image : {rasterSvg(line / "line.svg", 300), rasterPdf(line / "line.pdf", 300)})
	{
		EXPECT_EQ(decode(image).count, 0);
		// Across the stripe at the page's centre column (the scale bar below
		// it is 3 mm tall), then along it at its middle row.
		const auto [top, across] = longestDarkRun(image, true, image.cols / 2);
		EXPECT_NEAR(across, 0.010 / kInch * 300, 2);
		EXPECT_NEAR(longestDarkRun(image, false, top + across / 2).second, 0.15 / kInch * 300, 2);
	}
}

TEST(Target, BadOptionsAreOneLineAndWriteNothing)
{
	for (const auto& [args, expected] : std::vector<std::pair<std::string, std::string>>{
			 {"--id 587", "[target] tag_id = '587': expected an integer in [0, 586]"},
			 {"--size-m -0.08", "[target] size_m = '-0.08'"},
			 {"--type square", "[target] type = 'square': expected one of point | line"},
			 {"--page a5", "--page = 'a5': expected one of a4 | letter | fit"},
			 {"--size-m 0.3", "does not fit on the page (210 x 297 mm) (try --page fit)"},
			 {"--line-length-m 0", "--line-length-m = '0': expected a length in [0.01, 10] (m)"},
			 // Once cut to 31 digits in the SVG's width, with exit code 0.
			 {"--type line --page fit --line-length-m 1e300",
			  "--line-length-m = '1e+300': expected a length in [0.01, 10] (m)"},
			 // Once the hidden files adir/.svg and adir/.pdf.
			 {"--out adir/", "--out = 'adir/': expected a file name prefix (PREFIX.svg, PREFIX.pdf), not a folder"},
			 {"--out .", "--out = '.': expected a file name prefix"},
			 // TCLAP's own errors: one line with the hint, exit code 2.
			 {"--frobnicate", "--help"},
			 {"--id", "--help"},
			 {"--from no/such.ini", "no/such.ini"},
		 })
	{
		const test::fs::path dir = test::scratch("target_bad");
		test::fs::remove_all(dir);
		test::fs::create_directories(dir);
		const auto r = shell("cd " + quote(dir.string()) + " && " + TFSERVO_TARGET_EXE + " " + args);
		EXPECT_EQ(r.exit_code, 2) << args;
		EXPECT_NE(r.err.find(expected), std::string::npos) << args << "\n" << r.err;
		EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
		EXPECT_TRUE(test::fs::is_empty(dir)) << args;
	}
}
