#include "tfservo/render/PrintableTarget.h"

#include <tfservo/core/text.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <tuple>

namespace tfservo::render
{
using vision::TagBitmap;
using vision::tagBitmap;
namespace
{
// Layout (m): the page margin, the label text, the gaps between the label,
// the target and the scale bar.
constexpr double kMargin = 0.010;
constexpr double kFont = 0.003;
constexpr double kLine = 0.0045;  ///< baseline to baseline
constexpr double kGap = 0.004;
constexpr double kBarLength = 0.100, kBarHeight = 0.003, kBarStep = 0.010;
constexpr double kMetresPerPoint = 0.0254 / 72;

std::string mm(double m)
{
	char buf[32];
	std::snprintf(buf, sizeof(buf), "%.4f", m * 1e3);
	std::string s = buf;
	s.erase(s.find_last_not_of('0') + 1);
	if (s.back() == '.') s.pop_back();
	return s == "-0" ? "0" : s;
}

/// The target's own width and height (m): the tag with its quiet zone, or the
/// stripe.
std::pair<double, double> targetSize(const TargetOptions& t, const PrintOptions& p)
{
	if (t.type == TargetType::Line) return {p.line_length_m, t.line_width_m};
	const TagBitmap bitmap = tagBitmap(t.tag_family, t.tag_id);
	const double side = t.size_m * bitmap.cells / bitmap.border_cells;
	return {side, side};
}

std::string label(const TargetOptions& t, const PrintOptions& p)
{
	if (t.type == TargetType::Line)
		return "line stripe " + mm(t.line_width_m) + " mm wide, " + mm(p.line_length_m) + " mm long";
	return "AprilTag " + t.tag_family + " id " + std::to_string(t.tag_id) + ": black square " + mm(t.size_m) + " mm";
}
}  // namespace

std::pair<double, double> drawingSize(const TargetOptions& t, const PrintOptions& p)
{
	const auto [w, h] = targetSize(t, p);
	// Two label lines, the target, the bar and its numbers.
	return {std::max(w, kBarLength + 2 * kFont), 2 * kLine + kGap + h + 2 * kGap + kBarHeight + kLine};
}

std::pair<double, double> pageSize(const TargetOptions& t, const PrintOptions& p)
{
	switch (p.page)
	{
		case PageSize::A4: return {0.210, 0.297};
		case PageSize::Letter: return {8.5 * 0.0254, 11 * 0.0254};
		case PageSize::Fit: break;
	}
	const auto [w, h] = drawingSize(t, p);
	return {w + 2 * kMargin, h + 2 * kMargin};
}

Drawing printableTarget(const TargetOptions& t, const PrintOptions& p)
{
	const auto [content_w, content_h] = drawingSize(t, p);
	Drawing d;
	std::tie(d.width, d.height) = pageSize(t, p);
	if (content_w + 2 * kMargin > d.width + 1e-12 || content_h + 2 * kMargin > d.height + 1e-12)
		throw std::invalid_argument(
			"the drawing (" + mm(content_w) + " x " + mm(content_h) + " mm and " + mm(kMargin) +
			" mm margins) does not fit on the page (" + mm(d.width) + " x " + mm(d.height) + " mm)");
	// Centred on the page; the label and the bar start at the left edge.
	const double x0 = 0.5 * (d.width - content_w);
	double y = 0.5 * (d.height - content_h);

	d.texts.push_back({x0, y + kFont, kFont, label(t, p)});
	y += kLine;
	d.texts.push_back(
		{x0, y + kFont, kFont,
		 isTag(t.type) ? "cut along the dashed line, keeping the white border; print at 100 %"
					   : "keep light paper on both sides of the stripe; print at 100 %"});
	y += kLine + kGap;

	const auto [w, h] = targetSize(t, p);
	const double tx = x0 + 0.5 * (content_w - w);
	if (t.type == TargetType::Line)
		d.black.push_back({tx, y, w, h});
	else
	{
		// One rectangle per run of black cells along a row.
		const TagBitmap bitmap = tagBitmap(t.tag_family, t.tag_id);
		const double cell = w / bitmap.cells;
		for (int r = 0; r < bitmap.cells; ++r)
			for (int c = 0; c < bitmap.cells;)
			{
				if (!bitmap.black[r * bitmap.cells + c])
				{
					++c;
					continue;
				}
				int end = c;
				while (end < bitmap.cells && bitmap.black[r * bitmap.cells + end]) ++end;
				d.black.push_back({tx + c * cell, y + r * cell, (end - c) * cell, cell});
				c = end;
			}
		d.cut.push_back({tx, y, w, h});
	}
	y += h + 2 * kGap;

	// The scale bar: 10 mm segments, every other one black.
	for (double s = 0; s < kBarLength - 1e-9; s += 2 * kBarStep) d.black.push_back({x0 + s, y, kBarStep, kBarHeight});
	d.outline.push_back({x0, y, kBarLength, kBarHeight});
	y += kBarHeight + kFont + 0.001;
	for (const double at : {0.0, 0.5 * kBarLength, kBarLength})
	{
		const std::string text = at == kBarLength ? mm(at) + " mm" : mm(at);
		// Roughly centred under its tick (Helvetica digits are 0.556 em wide).
		d.texts.push_back({x0 + at - 0.5 * 0.556 * kFont * mm(at).size(), y, kFont, text});
	}
	return d;
}

std::string svgDocument(const Drawing& d, const std::string& title)
{
	auto rect = [](const Drawing::Rect& r) {
		return "M" + mm(r.x) + " " + mm(r.y) + "h" + mm(r.w) + "v" + mm(r.h) + "h" + mm(-r.w) + "z";
	};
	// User units are millimetres: width and height in mm, viewBox in mm.
	std::string s =
		"<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
		"<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" +
		mm(d.width) + "mm\" height=\"" + mm(d.height) + "mm\" viewBox=\"0 0 " + mm(d.width) + " " + mm(d.height) +
		"\">\n<title>" + htmlEscaped(title) +
		"</title>\n<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>\n<path fill=\"#000\" d=\"";
	for (const auto& r : d.black) s += rect(r);
	s += "\"/>\n";
	// Strokes just outside the shapes they outline.
	for (const auto& r : d.cut)
		s += "<rect x=\"" + mm(r.x - 0.0001) + "\" y=\"" + mm(r.y - 0.0001) + "\" width=\"" + mm(r.w + 0.0002) +
			 "\" height=\"" + mm(r.h + 0.0002) +
			 "\" fill=\"none\" stroke=\"#808080\" stroke-width=\"0.2\" stroke-dasharray=\"2 1\"/>\n";
	for (const auto& r : d.outline)
		s += "<rect x=\"" + mm(r.x) + "\" y=\"" + mm(r.y) + "\" width=\"" + mm(r.w) + "\" height=\"" + mm(r.h) +
			 "\" fill=\"none\" stroke=\"#000\" stroke-width=\"0.2\"/>\n";
	for (const auto& t : d.texts)
		s += "<text x=\"" + mm(t.x) + "\" y=\"" + mm(t.y) +
			 "\" font-family=\"Helvetica, Arial, sans-serif\" font-size=\"" + mm(t.size) + "\">" + htmlEscaped(t.text) +
			 "</text>\n";
	return s + "</svg>\n";
}

std::string pdfDocument(const Drawing& d, const std::string& title)
{
	auto pt = [](double m) {
		char buf[32];
		std::snprintf(buf, sizeof(buf), "%.3f", m / kMetresPerPoint);
		return std::string(buf);
	};
	auto literal = [](const std::string& s) {
		std::string e = "(";
		for (const char c : s)
		{
			if (c == '(' || c == ')' || c == '\\') e += '\\';
			e += c;
		}
		return e + ")";
	};
	// PDF's y axis points up from the bottom edge.
	auto re = [&](const Drawing::Rect& r) {
		return pt(r.x) + " " + pt(d.height - r.y - r.h) + " " + pt(r.w) + " " + pt(r.h) + " re\n";
	};
	std::string content = "1 g 0 0 " + pt(d.width) + " " + pt(d.height) + " re f\n0 g\n";
	for (const auto& r : d.black) content += re(r);
	content += "f\n";
	const double stroke = 0.0002;
	content += "0.5 G " + pt(stroke) + " w [" + pt(0.002) + " " + pt(0.001) + "] 0 d\n";
	for (auto r : d.cut)
	{
		r = {r.x - stroke / 2, r.y - stroke / 2, r.w + stroke, r.h + stroke};
		content += re(r) + "S\n";
	}
	content += "0 G [] 0 d\n";
	for (const auto& r : d.outline) content += re(r) + "S\n";
	for (const auto& t : d.texts)
		content += "BT /F1 " + pt(t.size) + " Tf " + pt(t.x) + " " + pt(d.height - t.y) + " Td " + literal(t.text) +
				   " Tj ET\n";

	const std::vector<std::string> objects = {
		"<< /Type /Catalog /Pages 2 0 R >>",
		"<< /Type /Pages /Kids [3 0 R] /Count 1 >>",
		"<< /Type /Page /Parent 2 0 R /MediaBox [0 0 " + pt(d.width) + " " + pt(d.height) +
			"] /Resources << /Font << /F1 5 0 R >> >> /Contents 4 0 R >>",
		"<< /Length " + std::to_string(content.size()) + " >>\nstream\n" + content + "endstream",
		"<< /Type /Font /Subtype /Type1 /BaseFont /Helvetica /Encoding /WinAnsiEncoding >>",
		"<< /Title " + literal(title) + " /Producer (tfservo-target) >>",
	};
	std::string s = "%PDF-1.4\n%\xe2\xe3\xcf\xd3\n";
	std::vector<std::size_t> offsets;
	for (std::size_t i = 0; i < objects.size(); ++i)
	{
		offsets.push_back(s.size());
		s += std::to_string(i + 1) + " 0 obj\n" + objects[i] + "\nendobj\n";
	}
	const std::size_t xref = s.size();
	s += "xref\n0 " + std::to_string(objects.size() + 1) + "\n0000000000 65535 f \n";
	for (const std::size_t o : offsets)
	{
		char entry[24];
		std::snprintf(entry, sizeof(entry), "%010zu 00000 n \n", o);
		s += entry;
	}
	return s + "trailer\n<< /Size " + std::to_string(objects.size() + 1) + " /Root 1 0 R /Info 6 0 R >>\nstartxref\n" +
		   std::to_string(xref) + "\n%%EOF\n";
}

}  // namespace tfservo::render
