/// Recording: rawlogs read back with MRPT's own reader (all observations,
/// labels, values), a writer killed with SIGKILL leaves every complete frame
/// readable, the trace is exact to the last bit; summary.json keeps its
/// layout, reads back through nlohmann, is valid UTF-8 whatever its strings
/// hold, and a failed write (a file-size limit, a full disk) is an error
/// naming the file that leaves no partial file; symlinks at the paths
/// written are replaced or refused, never written through; a JSON Lines file
/// has one document a line, keeps every line appended by a writer killed
/// with SIGKILL, and skips or cuts off a torn last line.

#include <tfservo/record/JsonLines.h>
#include <tfservo/record/JsonWriter.h>
#include <tfservo/record/RawlogWriter.h>
#include <tfservo/record/TraceWriter.h>
#include <tfservo/record/atomic_file.h>
#include <tfservo/record/gzip.h>
#include <tfservo/test/faults.h>

#include <gtest/gtest.h>
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/obs/CObservationComment.h>
#include <mrpt/obs/CObservationImage.h>
#include <mrpt/obs/CObservationRawDAQ.h>
#include <mrpt/obs/CObservationRobotPose.h>
#include <mrpt/serialization/CArchive.h>
#include <nlohmann/json.hpp>
#include <signal.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <thread>

using namespace tfservo;
using namespace tfservo::record;
namespace fs = std::filesystem;

namespace
{
/// A per-process scratch folder, removed when the tests end.
struct ScratchDir
{
	fs::path dir = fs::temp_directory_path() / ("tfservo_test_record_" + std::to_string(getpid()));
	ScratchDir() { fs::create_directories(dir); }
	~ScratchDir()
	{
		std::error_code ec;
		fs::remove_all(dir, ec);
	}
};

fs::path scratch(const std::string& name)
{
	static ScratchDir scratch_dir;
	return scratch_dir.dir / name;
}

mrpt::img::TCamera camera()
{
	mrpt::img::TCamera c;
	c.ncols = 64;
	c.nrows = 48;
	c.fx(800);
	c.fy(800);
	c.cx(32);
	c.cy(24);
	return c;
}

FrameRecord frame(int k)
{
	FrameRecord f;
	f.k = k;
	f.t = 0.04 * k;
	f.fMc.translation() << 0.1 * k, 0.2, 0.3;
	f.q.setConstant(6, 0.01 * k);
	f.qdot.setConstant(6, -0.001 * k);
	f.s = Eigen::Vector2d(0.1 + k, 0.2);
	f.s_star = Eigen::Vector2d(0, 0);
	f.error = f.s - f.s_star;
	f.h_s = 0.5 * k;
	f.det_j = std::cos(0.1 * k);
	return f;
}

mrpt::Clock::time_point stamp(int k) { return mrpt::Clock::fromDouble(1000.0 + 0.04 * k); }

/// Limits whose normalized positions are easy to check: q_end 0, range 2.
JointLimitsTpl<6> unitLimits()
{
	JointLimitsTpl<6> l;
	l.q_min.setConstant(-1);
	l.q_max.setConstant(1);
	return l;
}

}  // namespace

TEST(Gzip, ReadsBackWithMrptsGzStream)
{
	// Text that compresses, then bytes that do not; empty too.
	std::string text;
	for (int i = 0; i < 5000; ++i) text += "frame " + std::to_string(i % 37) + "\n";
	std::string noise(100000, '\0');
	std::mt19937 rng(4);
	for (auto& c : noise) c = static_cast<char>(rng());
	for (const std::string& data : {text, noise, std::string()})
	{
		const std::string gz = record::gzipped(data.data(), data.size(), 1);
		const auto file = scratch("gzip_round_trip.gz");
		record::writeFileAtomically(file.string(), gz);
		mrpt::io::CFileGZInputStream in(file.string());
		std::string back(data.size() + 16, '\0');
		const std::size_t n = in.Read(back.data(), back.size());
		back.resize(n);
		EXPECT_EQ(back, data) << data.size() << " bytes";
		EXPECT_EQ(static_cast<unsigned char>(gz[0]), 0x1f);	 // the gzip magic
		EXPECT_EQ(static_cast<unsigned char>(gz[1]), 0x8b);
	}
	EXPECT_LT(record::gzipped(text.data(), text.size(), 1).size(), text.size() / 10);
}

TEST(Rawlog, ReadsBackWithMrpt)
{
	const fs::path path = scratch("inline.rawlog");
	mrpt::img::CImage image(64, 48, mrpt::img::CH_GRAY);
	image.filledRectangle(0, 0, 63, 47, mrpt::img::TColor(128, 128, 128));
	{
		RawlogWriter w(path.string(), ImageStorage::Inline, camera());
		w.writeComment("[experiment]\nname = x\n", mrpt::Clock::fromDouble(1000));
		for (int k = 0; k < 3; ++k) w.writeFrame(frame(k), &image, stamp(k));
		EXPECT_EQ(w.observationsWritten(), 1u + 3 * 7);
	}
	const auto objs = readRawlog(path.string());
	ASSERT_EQ(objs.size(), 1u + 3 * 7);
	auto comment = std::dynamic_pointer_cast<mrpt::obs::CObservationComment>(objs[0]);
	ASSERT_TRUE(comment);
	EXPECT_EQ(comment->text, "[experiment]\nname = x\n");

	const char* labels[7] = {"CAMERA", "CAMERA_POSE", "JOINT_Q", "JOINT_DQ", "FEATURES", "FEATURE_ERROR", "COST"};
	for (int k = 0; k < 3; ++k)
	{
		for (int j = 0; j < 7; ++j)
		{
			auto obs = std::dynamic_pointer_cast<mrpt::obs::CObservation>(objs[1 + 7 * k + j]);
			ASSERT_TRUE(obs);
			EXPECT_EQ(obs->sensorLabel, labels[j]);
			EXPECT_EQ(mrpt::Clock::toDouble(obs->timestamp), 1000.0 + 0.04 * k);
		}
		auto img = std::dynamic_pointer_cast<mrpt::obs::CObservationImage>(objs[1 + 7 * k]);
		ASSERT_TRUE(img);
		EXPECT_EQ(img->image.getWidth(), 64u);
		EXPECT_EQ(img->cameraParams.fx(), 800);
		EXPECT_NEAR(img->cameraPose.x(), 0.1 * k, 1e-15);
		auto q = std::dynamic_pointer_cast<mrpt::obs::CObservationRawDAQ>(objs[3 + 7 * k]);
		ASSERT_TRUE(q);
		EXPECT_EQ(q->AIN_double, std::vector<double>(6, 0.01 * k));
		auto features = std::dynamic_pointer_cast<mrpt::obs::CObservationRawDAQ>(objs[5 + 7 * k]);
		EXPECT_EQ(features->AIN_double, (std::vector<double>{0.1 + k, 0.2}));
		EXPECT_EQ(features->AOUT_double, (std::vector<double>{0, 0}));
		auto cost = std::dynamic_pointer_cast<mrpt::obs::CObservationRawDAQ>(objs[7 + 7 * k]);
		EXPECT_EQ(cost->AIN_double, (std::vector<double>{0.5 * k, std::cos(0.1 * k)}));
	}
}

TEST(Rawlog, ExternalImagesGoBesideTheRawlog)
{
	const fs::path path = scratch("ext.rawlog");
	mrpt::img::CImage image(64, 48, mrpt::img::CH_GRAY);
	{
		RawlogWriter w(path.string(), ImageStorage::External, camera());
		w.writeFrame(frame(7), &image, stamp(7));
	}
	EXPECT_TRUE(fs::exists(path.parent_path() / "ext_Images" / "img_CAMERA_000007.png"));
	const auto objs = readRawlog(path.string());
	auto img = std::dynamic_pointer_cast<mrpt::obs::CObservationImage>(objs.at(0));
	ASSERT_TRUE(img);
	EXPECT_TRUE(img->image.isExternallyStored());
	EXPECT_EQ(img->image.getExternalStorageFile(), "img_CAMERA_000007.png");
}

TEST(Rawlog, KilledWriterLeavesEveryCompleteFrameReadable)
{
	const fs::path path = scratch("killed.rawlog");
	const pid_t child = fork();
	ASSERT_GE(child, 0);
	if (child == 0)
	{
		RawlogWriter w(path.string(), ImageStorage::None, camera());
		for (int k = 0;; ++k)
		{
			w.writeFrame(frame(k), nullptr, stamp(k));
			std::this_thread::sleep_for(std::chrono::milliseconds(1));
		}
	}
	std::this_thread::sleep_for(std::chrono::milliseconds(300));
	kill(child, SIGKILL);
	waitpid(child, nullptr, 0);

	const auto objs = readRawlog(path.string());
	const std::size_t frames = objs.size() / 6;	 // 6 observations per frame
	EXPECT_GT(frames, 10u);
	for (std::size_t k = 0; k < frames; ++k)
	{
		auto q = std::dynamic_pointer_cast<mrpt::obs::CObservationRawDAQ>(objs[6 * k + 1]);
		ASSERT_TRUE(q);
		EXPECT_EQ(q->sensorLabel, "JOINT_Q");
		EXPECT_EQ(q->AIN_double, std::vector<double>(6, 0.01 * k));
	}
}

TEST(Trace, HeaderAndExactValues)
{
	EXPECT_EQ(
		TraceWriter::header(2, false, 6),
		"frame,t,q1,q2,q3,q4,q5,q6,dq1,dq2,dq3,dq4,dq5,dq6,err_px,h_s,det_j,"
		"jl1,jl2,jl3,jl4,jl5,jl6,status,s1,s2,sd1,sd2");
	const fs::path path = scratch("trace.csv");
	FrameRecord row;
	row.q.setZero(6);
	row.qdot.setZero(6);
	row.k = 4;
	row.t = 0.16;
	row.q << M_PI, 1e-17, -0.3, 4, 5, 0.5;
	row.err_px = 12.5;
	row.status = RunStatus::Converged;
	row.s = Eigen::Vector2d(0.1, 1.0 / 3.0);
	row.s_star = Eigen::Vector2d(0, -2e-300);
	{
		TraceWriter w(path.string(), 2, false, unitLimits());
		w.write(row);
	}
	std::ifstream in(path);
	std::string header, line;
	std::getline(in, header);
	std::getline(in, line);
	std::vector<std::string> cells;
	std::stringstream ss(line);
	for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
	ASSERT_EQ(cells.size(), 28u);
	EXPECT_EQ(cells[0], "4");
	EXPECT_EQ(std::stod(cells[2]), M_PI);
	EXPECT_EQ(std::stod(cells[3]), 1e-17);
	// jl = (q - q_end) / (q_max - q_end): q itself with these limits.
	EXPECT_EQ(std::stod(cells[17]), M_PI);
	EXPECT_EQ(std::stod(cells[22]), 0.5);
	EXPECT_EQ(cells[23], "converged");
	EXPECT_EQ(std::stod(cells[25]), 1.0 / 3.0);
	EXPECT_EQ(std::stod(cells[27]), -2e-300);
}

TEST(Trace, TaskScaleColumnOnlyWhenAskedForAndLast)
{
	// limits = sns: 8 corner features and task_scale after every other column.
	EXPECT_EQ(TraceWriter::header(8, false, 6).find("task_scale"), std::string::npos);
	const std::string h = TraceWriter::header(8, true, 6);
	EXPECT_EQ(h, TraceWriter::header(8, false, 6) + ",task_scale");
	EXPECT_NE(h.find(",s8,sd1,"), std::string::npos);
	const fs::path path = scratch("trace_sns.csv");
	FrameRecord row;
	row.q.setZero(6);
	row.qdot.setZero(6);
	row.s.setLinSpaced(8, 1, 8);
	row.s_star.setZero(8);
	row.task_scale = 0.25;
	{
		TraceWriter w(path.string(), 8, true, unitLimits());
		w.write(row);
	}
	std::ifstream in(path);
	std::string header, line;
	std::getline(in, header);
	std::getline(in, line);
	EXPECT_EQ(header, h);
	EXPECT_EQ(line.substr(line.rfind(',') + 1), "0.25");
}

using nlohmann::ordered_json;

/// The layout summary.json has always had, written out by hand.
TEST(Json, KeepsTheSummaryLayout)
{
	ordered_json inner;
	inner["mm"] = std::vector<double>{740, -241.5};
	inner["none"] = std::vector<int>{};
	ordered_json o;
	o["name"] = "a \"quoted\"\nname";
	o["frames"] = 12;
	o["ok"] = true;
	o["q"] = inner;
	o["third"] = 1.0 / 3.0;
	o["err"] = std::nan("");
	EXPECT_EQ(
		jsonText(o),
		"{\n  \"name\": \"a \\\"quoted\\\"\\nname\",\n  \"frames\": 12,\n  \"ok\": true,\n"
		"  \"q\": {\n    \"mm\": [740, -241.5],\n    \"none\": []\n  },\n"
		"  \"third\": 0.33333333333333331,\n  \"err\": null\n}");
}

TEST(Json, ReadsBackThroughNlohmann)
{
	ordered_json deep;
	deep["level"] = 3;
	ordered_json mid;
	mid["zeta"] = deep;
	mid["alpha"] = std::vector<double>{1e-300, -2.5e17, M_PI};
	ordered_json o;
	o["z_first"] = mid;
	o["a_second"] = "x";
	o["inf"] = std::numeric_limits<double>::infinity();
	o["minus_inf"] = -std::numeric_limits<double>::infinity();
	o["nan"] = std::nan("");
	o["list"] = std::vector<double>{1.5, std::nan(""), 2};
	o["null"] = nullptr;

	const auto back = ordered_json::parse(jsonText(o));
	// Key order as inserted, at every level.
	std::vector<std::string> keys;
	for (const auto& [key, value] : back.items()) keys.push_back(key);
	EXPECT_EQ(keys, (std::vector<std::string>{"z_first", "a_second", "inf", "minus_inf", "nan", "list", "null"}));
	EXPECT_EQ(back["z_first"].begin().key(), "zeta");
	EXPECT_EQ(back["z_first"]["zeta"]["level"], 3);
	// %.17g reads back to the same bits.
	EXPECT_EQ(back["z_first"]["alpha"][0].get<double>(), 1e-300);
	EXPECT_EQ(back["z_first"]["alpha"][1].get<double>(), -2.5e17);
	EXPECT_EQ(back["z_first"]["alpha"][2].get<double>(), M_PI);
	EXPECT_EQ(back["a_second"], "x");
	// JSON has no inf or NaN: null.
	EXPECT_TRUE(back["inf"].is_null());
	EXPECT_TRUE(back["minus_inf"].is_null());
	EXPECT_TRUE(back["nan"].is_null());
	EXPECT_TRUE(back["list"][1].is_null());
	EXPECT_EQ(back["list"][2].get<double>(), 2.0);
	EXPECT_TRUE(back["null"].is_null());
}

TEST(Json, AnyBytesGiveValidUtf8)
{
	// Control characters are escaped and come back; each invalid UTF-8
	// sequence (a lone continuation byte, a lead byte without its
	// continuation, 0xff) becomes one U+FFFD, as Unicode recommends.
	ordered_json o;
	o["description"] = std::string("tab\t bell\x07 \x01\x1f nl\n ok\xc3\xa9 cont\x80 lead\xc3( ff\xff end");
	const std::string text = jsonText(o);
	const auto back = nlohmann::json::parse(text);
	EXPECT_EQ(
		back["description"].get<std::string>(),
		"tab\t bell\x07 \x01\x1f nl\n ok\xc3\xa9 cont\xef\xbf\xbd lead\xef\xbf\xbd( ff\xef\xbf\xbd end");
	for (const unsigned char c : text) EXPECT_TRUE(c >= 0x20 || c == '\n') << int(c);
}

namespace
{
std::string fileText(const fs::path& p)
{
	std::stringstream t;
	t << std::ifstream(p, std::ios::binary).rdbuf();
	return t.str();
}

/// `write` must throw std::runtime_error whose message holds `expected`.
template <class F>
void expectWriteError(F&& write, const std::string& expected)
{
	try
	{
		write();
		ADD_FAILURE() << "no error, expected " << expected;
	}
	catch (const std::runtime_error& e)
	{
		EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
	}
}
}  // namespace

TEST(Json, WritesAtomicallyAndChecksTheWrite)
{
	ordered_json o;
	o["frames"] = 3;
	const fs::path path = scratch("s.json");
	writeJsonFile(o, path.string());
	std::ifstream in(path);
	std::stringstream text;
	text << in.rdbuf();
	EXPECT_EQ(text.str(), "{\n  \"frames\": 3\n}\n");
	EXPECT_FALSE(fs::exists(path.string() + ".tmp"));

	// A folder that does not exist: the error names the file.
	const std::string nowhere = scratch("no/such/folder/s.json").string();
	try
	{
		writeJsonFile(o, nowhere);
		ADD_FAILURE() << "no error";
	}
	catch (const std::runtime_error& e)
	{
		EXPECT_NE(std::string(e.what()).find(nowhere), std::string::npos) << e.what();
	}

	// A symlink left at PATH.tmp is removed, not written through (here it
	// points at /dev/full, where every write fails); a symlink at PATH is
	// replaced by the file, its target untouched.
	const fs::path linked = scratch("linked.json"), target = scratch("target.txt");
	fs::create_symlink("/dev/full", linked.string() + ".tmp");
	writeJsonFile(o, linked.string());
	EXPECT_EQ(nlohmann::json::parse(std::ifstream(linked))["frames"], 3);
	std::ofstream(target) << "keep";
	fs::remove(linked);
	fs::create_symlink(target, linked);
	writeJsonFile(o, linked.string());
	EXPECT_FALSE(fs::is_symlink(linked));
	EXPECT_EQ(fileText(target), "keep");
}

TEST(Json, AFailedWriteLeavesTheOldFile)
{
	ordered_json o;
	o["frames"] = 3;
	const fs::path path = scratch("limited.json");
	writeJsonFile(o, path.string());
	o["description"] = std::string(4000, 'x');
	{
		// Files may not grow past 1000 bytes: the write fails (EFBIG).
		test::FileSizeLimit limit(1000);
		expectWriteError([&] { writeJsonFile(o, path.string()); }, path.string() + ": write error (File too large)");
	}
	EXPECT_EQ(fileText(path), "{\n  \"frames\": 3\n}\n");
	EXPECT_FALSE(fs::exists(path.string() + ".tmp"));
}

TEST(Json, AFullDiskIsAnErrorNamingTheFile)
{
	test::SmallDisk disk(scratch("full_disk"), 64 * 1024);
	if (!disk.mounted()) GTEST_SKIP() << "mounting a tmpfs needs root";
	ordered_json o;
	o["frames"] = 3;
	const fs::path path = disk.path() / "summary.json";
	writeJsonFile(o, path.string());
	disk.fill();
	o["description"] = std::string(8000, 'x');
	expectWriteError(
		[&] { writeJsonFile(o, path.string()); }, path.string() + ": write error (No space left on device)");
	EXPECT_EQ(nlohmann::json::parse(fileText(path))["frames"], 3);
	EXPECT_FALSE(fs::exists(path.string() + ".tmp"));
}

TEST(AtomicFile, PiecesArriveWholeOrNotAtAll)
{
	// Small pieces past the buffer, then one bigger than it: the file is
	// their concatenation, and only once committed.
	const fs::path path = scratch("streamed.md");
	std::string expected;
	{
		AtomicFile file(path.string());
		for (int i = 0; i < 20000; ++i)
		{
			const std::string piece = "| row " + std::to_string(i) + " |\n";
			file << piece;
			expected += piece;
		}
		const std::string big(300000, 'b');
		file << big;
		expected += big;
		EXPECT_FALSE(fs::exists(path)) << "visible before its commit";
		file.commit();
	}
	EXPECT_EQ(fileText(path), expected);
	EXPECT_FALSE(fs::exists(path.string() + ".tmp"));

	// Left uncommitted (an exception on the way): the old file stays, no
	// temporary file is left.
	{
		AtomicFile file(path.string());
		file << "half";
	}
	EXPECT_EQ(fileText(path), expected);
	EXPECT_FALSE(fs::exists(path.string() + ".tmp"));

	// A write that fails halfway names the file; the old one stays.
	{
		test::FileSizeLimit limit(100000);
		expectWriteError(
			[&] {
				AtomicFile file(path.string());
				for (int i = 0; i < 1000; ++i) file << std::string(1000, 'x');
				file.commit();
			},
			path.string() + ": write error (File too large)");
	}
	EXPECT_EQ(fileText(path), expected);
	EXPECT_FALSE(fs::exists(path.string() + ".tmp"));
}

TEST(Trace, WriteErrorsNameTheFileAndLinksAreRefused)
{
	const fs::path path = scratch("limited_trace.csv");
	FrameRecord row;
	row.q.setZero(6);
	row.qdot.setZero(6);
	row.s = row.s_star = Eigen::Vector2d(0.1, 0.2);
	{
		test::FileSizeLimit limit(2000);
		TraceWriter w(path.string(), 2, false, unitLimits());
		expectWriteError(
			[&] {
				for (int k = 0; k < 100; ++k) w.write(row);
			},
			path.string() + ": write error (File too large)");
	}
	// A symlink at the trace's path is an error, its target untouched.
	const fs::path link = scratch("link_trace.csv"), target = scratch("trace_target.txt");
	std::ofstream(target) << "keep";
	fs::create_symlink(target, link);
	expectWriteError(
		[&] { TraceWriter(link.string(), 2, false, unitLimits()); }, link.string() + ": cannot open for writing");
	EXPECT_EQ(fileText(target), "keep");
}

TEST(Rawlog, WriteErrorsNameTheFile)
{
	// Noise: 3 kB a frame that gzip cannot shrink.
	mrpt::img::CImage image(64, 48, mrpt::img::CH_GRAY);
	std::mt19937 rng(3);
	for (int v = 0; v < 48; ++v)
		for (int u = 0; u < 64; ++u) *image(u, v) = static_cast<uint8_t>(rng());
	// The rawlog itself grows past the limit.
	const fs::path path = scratch("limited.rawlog");
	{
		test::FileSizeLimit limit(20000);
		RawlogWriter w(path.string(), ImageStorage::Inline, camera());
		expectWriteError(
			[&] {
				for (int k = 0; k < 100; ++k) w.writeFrame(frame(k), &image, stamp(k));
			},
			path.string() + ": write error");
	}
	// An external PNG that cannot be written (before: a PNG of 0 bytes and
	// no error) is an error naming it.
	const fs::path ext = scratch("limited_ext.rawlog");
	{
		RawlogWriter w(ext.string(), ImageStorage::External, camera());
		test::FileSizeLimit limit(100);
		expectWriteError(
			[&] { w.writeFrame(frame(3), &image, stamp(3)); }, "img_CAMERA_000003.png: write error (File too large)");
	}
	EXPECT_FALSE(fs::exists(scratch("limited_ext_Images") / "img_CAMERA_000003.png"));
	// A symlink at the rawlog's path or at its images folder is refused.
	const fs::path target = scratch("rawlog_target");
	fs::create_directories(target);
	fs::create_symlink(target, scratch("linked_Images"));
	expectWriteError(
		[&] { RawlogWriter(scratch("linked.rawlog").string(), ImageStorage::External, camera()); },
		"linked_Images: a symlink");
	fs::create_symlink(target / "victim", scratch("linked2.rawlog"));
	expectWriteError(
		[&] { RawlogWriter(scratch("linked2.rawlog").string(), ImageStorage::None, camera()); },
		"linked2.rawlog: cannot open for writing");
	EXPECT_TRUE(fs::is_empty(target));
}

TEST(JsonLines, OneDocumentALineWithTheSummaryValues)
{
	ordered_json o;
	o["name"] = "a\nb";
	o["q"] = std::vector<double>{1.0 / 3.0, -2};
	o["err"] = std::nan("");
	o["inner"] = ordered_json{{"k", 1}};
	const std::string line = jsonLine(o);
	EXPECT_EQ(line, "{\"name\": \"a\\nb\", \"q\": [0.33333333333333331, -2], \"err\": null, \"inner\": {\"k\": 1}}");
	EXPECT_EQ(line.find('\n'), std::string::npos);
	EXPECT_EQ(nlohmann::json::parse(line)["q"][0].get<double>(), 1.0 / 3.0);
}

TEST(JsonLines, AppendsResumesAndCutsATornLastLine)
{
	const fs::path path = scratch("runs.jsonl");
	{
		JsonLinesWriter w(path.string(), true);
		w.append("{\"i\": 1}");
		w.append("{\"i\": 2}");
		w.close();
	}
	EXPECT_EQ(readCompleteLines(path.string()), (std::vector<std::string>{"{\"i\": 1}", "{\"i\": 2}"}));
	// A kill in the middle of a write leaves a line without its newline:
	// readers skip it and the next writer cuts it off.
	std::ofstream(path, std::ios::app) << "{\"i\": 3, \"tor";
	EXPECT_EQ(readCompleteLines(path.string()).size(), 2u);
	{
		JsonLinesWriter w(path.string(), false);
		w.append("{\"i\": 4}");
		w.close();
	}
	std::ifstream in(path);
	std::stringstream text;
	text << in.rdbuf();
	EXPECT_EQ(text.str(), "{\"i\": 1}\n{\"i\": 2}\n{\"i\": 4}\n");
	// truncate starts it again; a missing file has no lines.
	JsonLinesWriter(path.string(), true).close();
	EXPECT_TRUE(readCompleteLines(path.string()).empty());
	EXPECT_TRUE(readCompleteLines(scratch("none.jsonl").string()).empty());
}

TEST(JsonLines, KilledWriterLosesNoAppendedLine)
{
	const fs::path path = scratch("killed.jsonl");
	// What the writer claims to have appended, once append returned.
	auto* appended = static_cast<std::atomic<int>*>(
		mmap(nullptr, sizeof(std::atomic<int>), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0));
	ASSERT_NE(appended, MAP_FAILED);
	new (appended) std::atomic<int>(0);
	const pid_t child = fork();
	ASSERT_GE(child, 0);
	if (child == 0)
	{
		JsonLinesWriter w(path.string(), true);
		for (int i = 0;; ++i)
		{
			w.append("{\"i\": " + std::to_string(i) + ", \"pad\": \"" + std::string(200, 'x') + "\"}");
			appended->store(i + 1);
		}
	}
	std::this_thread::sleep_for(std::chrono::milliseconds(300));
	kill(child, SIGKILL);
	waitpid(child, nullptr, 0);
	const int claimed = appended->load();
	munmap(appended, sizeof(std::atomic<int>));
	const auto lines = readCompleteLines(path.string());
	EXPECT_GT(claimed, 10);
	ASSERT_GE(lines.size(), static_cast<std::size_t>(claimed));
	for (std::size_t i = 0; i < lines.size(); ++i)
		EXPECT_EQ(nlohmann::json::parse(lines[i])["i"].get<std::size_t>(), i);
}

TEST(JsonLines, AWriterOpeningBesideAnotherLosesNoneOfItsLines)
{
	// tfservo.run_planned's runs append to one runs.jsonl from processes of
	// their own: a writer's start (it cuts a torn last line) must never cut
	// the line another has just appended.
	const fs::path path = scratch("shared.jsonl");
	JsonLinesWriter(path.string(), true).close();
	constexpr int kChildLines = 3000, kOpenings = 300;
	const pid_t child = fork();
	ASSERT_GE(child, 0);
	if (child == 0)
	{
		JsonLinesWriter w(path.string(), false);
		for (int i = 0; i < kChildLines; ++i) w.append("{\"child\": " + std::to_string(i) + "}");
		w.close();
		_exit(0);
	}
	for (int i = 0; i < kOpenings; ++i)
	{
		JsonLinesWriter w(path.string(), false);
		w.append("{\"parent\": " + std::to_string(i) + "}");
		w.close();
	}
	int status = 0;
	waitpid(child, &status, 0);
	ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
	int child_lines = 0, parent_lines = 0;
	for (const auto& line : readCompleteLines(path.string()))
	{
		const auto j = nlohmann::json::parse(line);
		(j.contains("child") ? child_lines : parent_lines) += 1;
	}
	EXPECT_EQ(child_lines, kChildLines);
	EXPECT_EQ(parent_lines, kOpenings);
}

TEST(JsonLines, AShortWriteReportsTheRealError)
{
	// A line that crosses the size limit is written in part, without an
	// errno: the error said "write error (Success)".
	const fs::path path = scratch("short_write.jsonl");
	JsonLinesWriter w(path.string(), true);
	const test::FileSizeLimit limit(100);
	expectWriteError(
		[&] { w.append("{\"x\": \"" + std::string(300, 'x') + "\"}"); },
		path.string() + ": write error (File too large)");
}

/// runs.jsonl was opened through a symlink, truncating its target outside
/// the folder (on resume, or appending to it): a link is refused, its
/// target untouched.
TEST(JsonLines, ALinkAtItsPathIsRefusedAndItsTargetUntouched)
{
	const fs::path target = scratch("outside.txt"), link = scratch("runs-link.jsonl");
	std::ofstream(target) << "someone else's file\n";
	fs::create_symlink(target, link);
	for (const bool truncate : {true, false})
	{
		EXPECT_THROW(JsonLinesWriter(link.string(), truncate), std::runtime_error) << truncate;
		std::ifstream in(target);
		EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "someone else's file\n") << truncate;
	}
}

TEST(JsonLines, AFailedWriteNamesTheFile)
{
	const fs::path full = scratch("full.jsonl");
	fs::create_symlink("/dev/full", full);
	try
	{
		JsonLinesWriter w(full.string(), false);
		w.append("{}");
		w.close();
		ADD_FAILURE() << "no error";
	}
	catch (const std::runtime_error& e)
	{
		EXPECT_NE(std::string(e.what()).find(full.string()), std::string::npos) << e.what();
	}
	try
	{
		JsonLinesWriter w(scratch("no/such/folder/x.jsonl").string(), true);
		ADD_FAILURE() << "no error";
	}
	catch (const std::runtime_error& e)
	{
		EXPECT_NE(std::string(e.what()).find("no/such/folder/x.jsonl"), std::string::npos) << e.what();
	}
}
