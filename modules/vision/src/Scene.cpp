#include <tfservo/vision/Scene.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace tfservo::vision
{
namespace
{
constexpr double kNearZ = 1e-3;
/// Samples per pixel side where a tag pixel straddles cell boundaries.
constexpr int kSuper = 8;

/// Coverage for a fixed edge direction: s1 <= s2 are |nx|, |ny| sorted.
inline double coverage(double d, double s1, double s2)
{
	const double outer = 0.5 * (s1 + s2), inner = 0.5 * (s2 - s1);
	if (d <= -outer) return 0;
	if (d >= outer) return 1;
	if (s1 < 1e-9) return 0.5 + d / s2;
	if (d < -inner) return (d + outer) * (d + outer) / (2 * s1 * s2);
	if (d <= inner) return 0.5 + d / s2;
	return 1 - (outer - d) * (outer - d) / (2 * s1 * s2);
}

/// A linear image function g(u, v) = a u + b v + c scaled to a signed
/// distance (px) to its zero line, with what coverage() needs.
struct Edge
{
	double a = 0, b = 0, c = 1, s1 = 0, s2 = 1;
	bool constant = false;	///< the zero line is at infinity: g has one sign

	explicit Edge(const Eigen::Vector3d& g)
	{
		const double n = std::hypot(g.x(), g.y());
		if (n < 1e-12 * std::fabs(g.z()))
		{
			constant = true;
			c = g.z() > 0 ? 1e9 : -1e9;
			return;
		}
		a = g.x() / n;
		b = g.y() / n;
		c = g.z() / n;
		s1 = std::min(std::fabs(a), std::fabs(b));
		s2 = std::max(std::fabs(a), std::fabs(b));
	}
	double distance(double u, double v) const { return a * u + b * v + c; }
	double cover(double d) const { return constant ? (d > 0) : coverage(d, s1, s2); }
};
}  // namespace

double edgeCoverage(double d, double nx, double ny)
{
	return coverage(d, std::min(std::fabs(nx), std::fabs(ny)), std::max(std::fabs(nx), std::fabs(ny)));
}

Scene::Scene(const CameraOptions& camera, const TargetOptions& target, std::uint64_t seed)
	: camera_(camera), target_(target), rng_(seed)
{
	const Intrinsics& K = camera_.intrinsics;
	background_.create(K.height, K.width, CV_8UC1);
	if (target_.background == Background::Uniform)
		background_.setTo(cv::Scalar(target_.background_grey));
	else
	{
		// Smooth blobs about 16 px across, +-40 grey levels around the mean;
		// its own generator so that the noise sequence does not depend on it.
		cv::RNG texture_rng(seed ^ 0x9e3779b97f4a7c15ULL);
		cv::Mat coarse(K.height / 16 + 2, K.width / 16 + 2, CV_32F), fine;
		texture_rng.fill(coarse, cv::RNG::UNIFORM, -40.0, 40.0);
		cv::resize(coarse, fine, cv::Size(K.width, K.height), 0, 0, cv::INTER_CUBIC);
		fine.convertTo(background_, CV_8U, 1.0, target_.background_grey);
	}

	if (target_.type == TargetType::Point)
	{
		const TagBitmap bitmap = tagBitmap(target_.tag_family, target_.tag_id);
		// The library's own rendering of the code: its cells with the black
		// border border_cells wide, white ring outside it.
		cells_.create(bitmap.cells, bitmap.cells, CV_32F);
		for (int l = 0; l < bitmap.cells * bitmap.cells; ++l)
			cells_.ptr<float>()[l] = static_cast<float>(bitmap.black[l] ? target_.dark_grey : target_.light_grey);
		cell_m_ = target_.size_m / bitmap.border_cells;
		cell_u8_.resize(cells_.total());
		for (std::size_t l = 0; l < cell_u8_.size(); ++l)
			cell_u8_[l] = static_cast<uint8_t>(std::lround(cells_.ptr<float>()[l]));
	}
	if (camera_.noise_std > 0) noise_.create(K.height, K.width, CV_16S);
}

TargetSheet Scene::targetSheet(double px_per_m) const
{
	TargetSheet sheet;
	if (target_.type == TargetType::Point)
	{
		cv::Mat(cells_.rows, cells_.cols, CV_8U, const_cast<uint8_t*>(cell_u8_.data())).copyTo(sheet.grey);
		sheet.width_m = sheet.height_m = cells_.cols * cell_m_;
		return sheet;
	}
	const double side_m = std::max(0.3, 30 * target_.line_width_m);
	const int n = std::max(2, static_cast<int>(std::lround(side_m * px_per_m)));
	sheet.grey.create(n, n, CV_8U);
	for (int r = 0; r < n; ++r)
	{
		const double y = ((r + 0.5) / n - 0.5) * side_m;
		sheet.grey.row(r).setTo(std::fabs(y) < 0.5 * target_.line_width_m ? target_.dark_grey : target_.light_grey);
	}
	sheet.width_m = sheet.height_m = side_m;
	return sheet;
}

Eigen::Matrix3d Scene::planeToImage(const Eigen::Isometry3d& cMt) const
{
	const Intrinsics& K = camera_.intrinsics;
	Eigen::Matrix3d Km;
	Km << K.fx, 0, K.cx, 0, K.fy, K.cy, 0, 0, 1;
	Eigen::Matrix3d M;
	M << cMt.linear().col(0), cMt.linear().col(1), cMt.translation();
	return Km * M;
}

void Scene::render(const Eigen::Isometry3d& cMt, cv::Mat& image)
{
	background_.copyTo(image);
	if (target_.type == TargetType::Point)
		renderTag(cMt, image);
	else
		renderLine(cMt, image);
	if (camera_.blur_sigma_px > 0)
		cv::GaussianBlur(image, image, cv::Size(0, 0), camera_.blur_sigma_px);
	if (camera_.noise_std > 0)
	{
		rng_.fill(noise_, cv::RNG::NORMAL, 0.0, camera_.noise_std);
		cv::add(image, noise_, image, cv::noArray(), CV_8U);
	}
}

void Scene::renderTag(const Eigen::Isometry3d& cMt, cv::Mat& image)
{
	const Intrinsics& K = camera_.intrinsics;
	const int n_cells = cells_.cols;
	const double half_m = 0.5 * n_cells * cell_m_;	// quiet zone included

	// Pixel bounds of the target: its projected corners when all are in
	// front of the camera, else the whole image with a per-sample depth test.
	double u0 = 0, u1 = K.width - 1, v0 = 0, v1 = K.height - 1;
	bool clipped = false;
	{
		double umin = 1e300, umax = -1e300, vmin = 1e300, vmax = -1e300;
		for (int i = 0; i < 4; ++i)
		{
			const Eigen::Vector3d P =
				cMt * Eigen::Vector3d((i & 1 ? 1 : -1) * half_m, (i & 2 ? 1 : -1) * half_m, 0);
			if (P.z() < kNearZ)
			{
				clipped = true;
				break;
			}
			const Eigen::Vector2d p = K.pixel(P.head<2>() / P.z());
			umin = std::min(umin, p.x());
			umax = std::max(umax, p.x());
			vmin = std::min(vmin, p.y());
			vmax = std::max(vmax, p.y());
		}
		if (!clipped)
		{
			u0 = std::max(u0, std::floor(umin));
			u1 = std::min(u1, std::ceil(umax));
			v0 = std::max(v0, std::floor(vmin));
			v1 = std::min(v1, std::ceil(vmax));
		}
	}
	if (u0 > u1 || v0 > v1) return;
	const int iu0 = static_cast<int>(u0), iu1 = static_cast<int>(u1);
	const int iv0 = static_cast<int>(v0), iv1 = static_cast<int>(v1);

	const Eigen::Matrix3d Hinv = planeToImage(cMt).inverse();
	const double inv_cell = 1.0 / cell_m_, shift = 0.5 * n_cells;
	// Cell coordinates of an image point, or NaN off the (front of the) target.
	auto cellAt = [&](double u, double v, float& cx, float& cy) {
		const Eigen::Vector3d p = Hinv * Eigen::Vector3d(u, v, 1);
		if (p.z() <= 0)
		{
			cx = cy = std::numeric_limits<float>::quiet_NaN();
			return;
		}
		cx = static_cast<float>(p.x() / p.z() * inv_cell + shift);
		cy = static_cast<float>(p.y() / p.z() * inv_cell + shift);
	};
	// A cell label: its index, or -1 for background.
	auto label = [&](float cx, float cy) {
		if (!(cx >= 0 && cy >= 0 && cx < n_cells && cy < n_cells)) return -1;
		return static_cast<int>(cy) * n_cells + static_cast<int>(cx);
	};

	// Pixel corners are shared by four pixels: one row of them at a time.
	const int n = iu1 - iu0 + 2;
	corner_x_.resize(2 * n);
	corner_y_.resize(2 * n);
	float* top_x = corner_x_.data();
	float* top_y = corner_y_.data();
	float* bot_x = top_x + n;
	float* bot_y = top_y + n;
	for (int i = 0; i < n; ++i) cellAt(iu0 + i - 0.5, iv0 - 0.5, top_x[i], top_y[i]);

	const float* cells = cells_.ptr<float>();
	for (int v = iv0; v <= iv1; ++v)
	{
		for (int i = 0; i < n; ++i) cellAt(iu0 + i - 0.5, v + 0.5, bot_x[i], bot_y[i]);
		uint8_t* row = image.ptr<uint8_t>(v);
		const uint8_t* bg = background_.ptr<uint8_t>(v);
		for (int u = iu0; u <= iu1; ++u)
		{
			const int i = u - iu0;
			const int l = label(top_x[i], top_y[i]);
			if (l == label(top_x[i + 1], top_y[i + 1]) &&
				l == label(bot_x[i], bot_y[i]) &&
				l == label(bot_x[i + 1], bot_y[i + 1]))
			{
				if (l >= 0) row[u] = cell_u8_[l];
				continue;
			}
			// Straddles a cell boundary. All four corners in front of the
			// camera: the pixel maps into the convex hull of its mapped
			// corners, so every sample below falls in a cell of their
			// bounding box (padded against rounding). If all those cells
			// (and the background, when the box leaves the tag) have one
			// grey level, the average of the samples is that level exactly:
			// the boundary is not an edge of the picture.
			{
				const float xs[4] = {top_x[i], top_x[i + 1], bot_x[i], bot_x[i + 1]};
				const float ys[4] = {top_y[i], top_y[i + 1], bot_y[i], bot_y[i + 1]};
				float x0 = xs[0], x1 = xs[0], y0 = ys[0], y1 = ys[0];
				bool in_front = true;  // no corner NaN, i.e. behind the camera
				for (int c = 0; c < 4; ++c)
				{
					in_front = in_front && !std::isnan(xs[c]) && !std::isnan(ys[c]);
					x0 = std::min(x0, xs[c]);
					x1 = std::max(x1, xs[c]);
					y0 = std::min(y0, ys[c]);
					y1 = std::max(y1, ys[c]);
				}
				constexpr float kPad = 1e-3f;
				if (in_front && x1 - x0 < 3 && y1 - y0 < 3)
				{
					const int c0 = static_cast<int>(std::floor(x0 - kPad));
					const int c1 = static_cast<int>(std::floor(x1 + kPad));
					const int r0 = static_cast<int>(std::floor(y0 - kPad));
					const int r1 = static_cast<int>(std::floor(y1 + kPad));
					const double grey0 =
						c0 >= 0 && r0 >= 0 && c0 < n_cells && r0 < n_cells
							? cells[r0 * n_cells + c0]
							: bg[u];
					bool one_grey = true;
					for (int r = r0; r <= r1 && one_grey; ++r)
						for (int c = c0; c <= c1 && one_grey; ++c)
						{
							const double grey =
								c >= 0 && r >= 0 && c < n_cells && r < n_cells
									? cells[r * n_cells + c]
									: bg[u];
							one_grey = grey == grey0;
						}
					if (one_grey)
					{
						row[u] = static_cast<uint8_t>(std::lround(grey0));
						continue;
					}
					// Two cells side by side, A = (c0, r0) and B = (c1, r1): one
					// grid line k between them, cx = k (vertical) or cy = k. A
					// sample is in B iff G = g . (u, v, 1) > 0, G = (c - k) W
					// with c its cell coordinate and W > 0 its depth term: a
					// side test without a division. Within 1e-4 cells of the
					// line (far above the rounding of cellAt) the sample is
					// computed as below. The sum is exact in any order.
					const bool vertical = c1 == c0 + 1 && r1 == r0;
					if (vertical || (r1 == r0 + 1 && c1 == c0))
					{
						const double grey1 =
							c1 >= 0 && r1 >= 0 && c1 < n_cells && r1 < n_cells
								? cells[r1 * n_cells + c1]
								: bg[u];
						const double k = vertical ? c1 : r1;
						const Eigen::Vector3d w = Hinv.row(2).transpose();
						const Eigen::Vector3d g =
							inv_cell * Hinv.row(vertical ? 0 : 1).transpose() + (shift - k) * w;
						constexpr double kBand = 1e-4;
						double sum = 0;
						for (int sy = 0; sy < kSuper; ++sy)
							for (int sx = 0; sx < kSuper; ++sx)
							{
								const double us = u - 0.5 + (sx + 0.5) / kSuper;
								const double vs = v - 0.5 + (sy + 0.5) / kSuper;
								const double G = g[0] * us + g[1] * vs + g[2];
								const double Ws = w[0] * us + w[1] * vs + w[2];
								if (G > kBand * Ws)
									sum += grey1;
								else if (G < -kBand * Ws)
									sum += grey0;
								else
								{
									float cx, cy;
									cellAt(us, vs, cx, cy);
									const int ls = label(cx, cy);
									sum += ls >= 0 ? cells[ls] : bg[u];
								}
							}
						row[u] = static_cast<uint8_t>(std::lround(sum / (kSuper * kSuper)));
						continue;
					}
				}
			}
			// An edge: average kSuper x kSuper samples, by lines of kSuper
			// samples across the edge's direction (columns when only a
			// vertical boundary separates the corners). When both ends of a
			// line are well inside one cell (a convex square), or well
			// outside the tag on one side of it (a half-plane), every sample
			// of the line is too and has that grey level. The grey levels
			// are floats, so their sum is exact in any order: the result is
			// the full average's.
			const bool by_columns = label(top_x[i], top_y[i]) == label(bot_x[i], bot_y[i]) &&
									label(top_x[i + 1], top_y[i + 1]) ==
										label(bot_x[i + 1], bot_y[i + 1]);
			auto sampleAt = [&](int along, int across, float& cx, float& cy) {
				const int sx = by_columns ? across : along, sy = by_columns ? along : across;
				cellAt(u - 0.5 + (sx + 0.5) / kSuper, v - 0.5 + (sy + 0.5) / kSuper, cx, cy);
			};
			auto greyOf = [&](float cx, float cy) {
				const int ls = label(cx, cy);
				return ls >= 0 ? static_cast<double>(cells[ls]) : static_cast<double>(bg[u]);
			};
			double sum = 0;
			for (int across = 0; across < kSuper; ++across)
			{
				float ax, ay, bx, by;
				sampleAt(0, across, ax, ay);
				sampleAt(kSuper - 1, across, bx, by);
				constexpr float kPad = 1e-3f;
				const float lo_x = std::min(ax, bx) - kPad, hi_x = std::max(ax, bx) + kPad;
				const float lo_y = std::min(ay, by) - kPad, hi_y = std::max(ay, by) + kPad;
				const bool finite = !std::isnan(ax) && !std::isnan(ay) && !std::isnan(bx) &&
									!std::isnan(by);
				const bool one_cell = finite && std::floor(lo_x) == std::floor(hi_x) &&
									  std::floor(lo_y) == std::floor(hi_y) && lo_x >= 0 &&
									  lo_y >= 0 && hi_x < n_cells && hi_y < n_cells;
				const bool outside = finite && (hi_x < 0 || hi_y < 0 || lo_x >= n_cells ||
												lo_y >= n_cells);
				if (one_cell || outside)
				{
					sum += kSuper * greyOf(ax, ay);
					continue;
				}
				sum += greyOf(ax, ay) + greyOf(bx, by);
				for (int along = 1; along < kSuper - 1; ++along)
				{
					float cx, cy;
					sampleAt(along, across, cx, cy);
					sum += greyOf(cx, cy);
				}
			}
			row[u] = static_cast<uint8_t>(std::lround(sum / (kSuper * kSuper)));
		}
		std::swap(top_x, bot_x);
		std::swap(top_y, bot_y);
	}
}

void Scene::renderLine(const Eigen::Isometry3d& cMt, cv::Mat& image)
{
	const Intrinsics& K = camera_.intrinsics;
	// Hinv maps a pixel to (X', Y', W'), the plane point being (X'/W', Y'/W')
	// and the point in front of the camera iff W' > 0. The stripe |Y| < w/2
	// is then {w/2 W' - Y' > 0} and {w/2 W' + Y' > 0}: two image half-planes
	// (whose intersection lies in front), the plane's visible part a third.
	const Eigen::Matrix3d Hinv = planeToImage(cMt).inverse();
	const Eigen::Vector3d W = Hinv.row(2).transpose(), Y = Hinv.row(1).transpose();
	const double hw = 0.5 * target_.line_width_m;
	const Edge front(W), side_a(hw * W - Y), side_b(hw * W + Y);
	const double light = target_.light_grey, dark = target_.dark_grey;
	const auto light_u8 = static_cast<uint8_t>(std::lround(light));
	const auto dark_u8 = static_cast<uint8_t>(std::lround(dark));

	const Edge* edges[3] = {&front, &side_a, &side_b};

	for (int v = 0; v < K.height; ++v)
	{
		uint8_t* row = image.ptr<uint8_t>(v);
		const double df0 = front.distance(0, v), da0 = side_a.distance(0, v),
					 db0 = side_b.distance(0, v);
		// Pixel u of this row; false when it is background only.
		auto pixel = [&](int u) {
			// Signed distances (px) of the pixel centre to the three edges.
			const double df = df0 + u * front.a, da = da0 + u * side_a.a,
						 db = db0 + u * side_b.a;
			if (df <= -1) return false;	 // background only
			if (df >= 1 && std::fabs(da) >= 1 && std::fabs(db) >= 1)
			{
				// Wholly on the plane, wholly in or out of the stripe: the
				// general formula below gives exactly dark or light.
				row[u] = da > 0 && db > 0 ? dark_u8 : light_u8;
				return true;
			}
			const double plane = front.cover(df);
			const double stripe = std::min(
				std::max(0.0, side_a.cover(da) + side_b.cover(db) - 1), plane);
			const double value =
				row[u] * (1 - plane) + light * (plane - stripe) + dark * stripe;
			row[u] = static_cast<uint8_t>(std::lround(value));
			return true;
		};
		// The pixels within 1 px (plus a margin far above rounding) of an
		// edge, as up to 3 column ranges; between them no edge is near, so
		// the distances keep their signs and stay beyond +-1 along a run:
		// every pixel of a run is what its first pixel is.
		int lo[3], hi[3], n = 0;
		const double d0[3] = {df0, da0, db0};
		constexpr double kMargin = 1e-6;
		for (int e = 0; e < 3; ++e)
		{
			const double a = edges[e]->a;
			if (std::fabs(a) < 1e-9)
			{
				// Parallel to the row: near everywhere or nowhere.
				if (std::fabs(d0[e]) < 1 + kMargin + 1e-9 * K.width)
				{
					lo[n] = 0;
					hi[n++] = K.width - 1;
				}
				continue;
			}
			double u0 = (-1 - kMargin - d0[e]) / a, u1 = (1 + kMargin - d0[e]) / a;
			if (u0 > u1) std::swap(u0, u1);
			if (u1 < 0 || u0 > K.width - 1) continue;
			lo[n] = static_cast<int>(std::max(0.0, std::floor(u0)));
			hi[n++] = static_cast<int>(std::min<double>(K.width - 1, std::ceil(u1)));
		}
		// Sort the ranges by their start (3 at most).
		for (int i = 1; i < n; ++i)
			for (int j = i; j > 0 && lo[j] < lo[j - 1]; --j)
			{
				std::swap(lo[j], lo[j - 1]);
				std::swap(hi[j], hi[j - 1]);
			}
		auto run = [&](int first, int last) {
			if (first > last || !pixel(first)) return;
			std::memset(row + first + 1, row[first], last - first);
		};
		int u = 0;
		for (int i = 0; i < n; ++i)
		{
			run(u, lo[i] - 1);
			for (int x = std::max(u, lo[i]); x <= hi[i]; ++x) pixel(x);
			u = std::max(u, hi[i] + 1);
		}
		run(u, K.width - 1);
	}
}

}  // namespace tfservo::vision
