#pragma once
/// The checks a URDF's text passes before urdfdom's XML parser reads it.
/// That parser (TinyXML 2.6) descends recursively, one call per nested
/// element, and a document nested some 37,000 deep overflows the
/// stack: the process dies without a word. The text is measured first by a
/// linear scan that follows TinyXML's own reading of the markup.

#include <tfservo/robot/UrdfChain.h>

#include <string>
#include <string_view>

namespace tfservo::robot
{
/// Throws UrdfError naming `file`, the line and the element, when `text`
/// (the whole file) nests elements deeper than kMaxUrdfXmlDepth as TinyXML
/// reads it, or is not UTF-8 (TinyXML skips some byte sequences of UTF-8
/// as spaces and others by the length their first byte announces: the scan
/// follows its reading of valid UTF-8 only, which is what XML is unless it
/// declares otherwise, and what every URDF is).
void checkXmlNesting(std::string_view text, const std::string& file);

}  // namespace tfservo::robot
