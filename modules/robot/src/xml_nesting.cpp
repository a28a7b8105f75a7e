#include "xml_nesting.h"

#include <tfservo/core/text.h>
#include <tfservo/robot/UrdfChain.h>

#include <algorithm>
#include <cctype>
#include <vector>

namespace tfservo::robot
{
namespace
{
/// TinyXML's IsWhiteSpace, IsAlpha, IsAlphaNum: every byte from 127 on is a
/// letter to it.
bool isSpace(unsigned char c) { return c == ' ' || (c >= '\t' && c <= '\r'); }
bool isNameStart(unsigned char c) { return c >= 127 || std::isalpha(c) || c == '_'; }
bool isNameByte(unsigned char c) { return c >= 127 || std::isalnum(c) || c == '_' || c == '-' || c == '.' || c == ':'; }

/// A walk over the text as TinyXML 2.6 parses it (tinyxmlparser.cpp:
/// TiXmlNode::Identify, TiXmlElement::Parse and ReadValue, TiXmlAttribute,
/// TiXmlDeclaration, TiXmlComment, TiXmlUnknown, TiXmlText), iterative, with
/// the names of the open elements as its stack. Where TinyXML stops on an
/// error the walk stops too: the parser goes no deeper after it. Markup
/// TinyXML skips (comments, CDATA, `<!...>`, quoted attribute values) is
/// skipped as it skips it, so that no `</x>` hidden there counts as a close.
class NestingWalk
{
   public:
	explicit NestingWalk(std::string_view text) : s_(text.substr(0, text.find('\0'))) {}

	/// The offset of the first element deeper than `limit` (a self-closed
	/// one too: TinyXML parses it one call deeper), or npos.
	std::size_t firstTooDeep(std::size_t limit)
	{
		limit_ = limit;
		// A byte-order mark at the start only (TinyXML skips it there).
		std::size_t p = s_.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0;
		while (p != npos && too_deep_at_ == npos)
		{
			if (open_.empty())
			{
				// The document: nodes after white space; text ends it.
				p = skipSpace(p);
				if (p == s_.size() || s_[p] != '<') return npos;
			}
			else
			{
				// An element's value: text up to the next '<'.
				p = textUpTo(p, '<');
				if (p == npos) return npos;
				if (at(p, "</"))
				{
					p = endTag(p);
					continue;
				}
			}
			p = node(p);
		}
		return too_deep_at_;
	}

	/// The element firstTooDeep found.
	std::string_view tooDeepElement() const { return too_deep_name_; }

   private:
	static constexpr std::size_t npos = std::string_view::npos;

	bool at(std::size_t p, std::string_view what) const { return s_.compare(p, what.size(), what) == 0; }
	bool atIgnoringCase(std::size_t p, std::string_view what) const
	{
		if (s_.size() - p < what.size()) return false;
		for (std::size_t k = 0; k < what.size(); ++k)
			if (std::tolower(static_cast<unsigned char>(s_[p + k])) != what[k]) return false;
		return true;
	}
	unsigned char byte(std::size_t p) const { return p < s_.size() ? static_cast<unsigned char>(s_[p]) : 0; }
	std::size_t skipSpace(std::size_t p) const
	{
		while (p < s_.size() && isSpace(byte(p))) ++p;
		return p;
	}
	/// Past the first `what` from p, or npos (TinyXML's end of input).
	std::size_t past(std::size_t p, std::string_view what) const
	{
		const std::size_t q = s_.find(what, p);
		return q == npos ? npos : q + what.size();
	}

	/// The node at '<' p (TiXmlNode::Identify's order), to the offset after it.
	std::size_t node(std::size_t p)
	{
		if (atIgnoringCase(p, "<?xml")) return declaration(p + 5);
		if (at(p, "<!--")) return past(p + 4, "-->");
		if (at(p, "<![CDATA[")) return past(p + 9, "]]>");
		if (isNameStart(byte(p + 1))) return element(p + 1);
		return past(p + 1, ">");  // TiXmlUnknown: anything else, to the first '>'
	}

	/// `</name>` closing the innermost open element, TinyXML's way: the exact
	/// name (or a prefix of what is written), white space, '>'.
	std::size_t endTag(std::size_t p)
	{
		const std::string_view name = open_.back();
		if (!at(p + 2, name)) return npos;
		p = skipSpace(p + 2 + name.size());
		if (byte(p) != '>') return npos;
		open_.pop_back();
		return p + 1;
	}

	/// TiXmlBase::GetEntity at '&' p, to the offset after it, npos where
	/// TinyXML fails. `&#x...;` and `&#...;` run to the next ';' and are
	/// read back from it to the nearest 'x' or '#': `&#x</a>x1;` is one
	/// entity to TinyXML, `</a>` and all.
	std::size_t entity(std::size_t p) const
	{
		if (byte(p + 1) != '#' || byte(p + 2) == 0) return p + 1;  // &amp; and the like hold no markup
		const bool hex = byte(p + 2) == 'x';
		if (hex && byte(p + 3) == 0) return npos;
		const std::size_t end = s_.find(';', p + (hex ? 3 : 2));
		if (end == npos) return npos;
		for (std::size_t q = end - 1; byte(q) != (hex ? 'x' : '#'); --q)
			if (!(hex ? std::isxdigit(byte(q)) : std::isdigit(byte(q)))) return npos;
		return end + 1;
	}

	/// TiXmlBase::ReadText's walk to `stop` from p (entities read as
	/// TinyXML reads them), or npos.
	std::size_t textUpTo(std::size_t p, char stop) const
	{
		while (p < s_.size() && s_[p] != stop) p = s_[p] == '&' ? entity(p) : p + 1;
		return p < s_.size() ? p : npos;
	}

	std::size_t name(std::size_t p) const
	{
		if (!isNameStart(byte(p))) return npos;
		while (isNameByte(byte(p))) ++p;
		return p;
	}

	/// TiXmlAttribute::Parse from its name: name, '=', a value quoted with '
	/// or ", or unquoted up to white space, '/' or '>'.
	std::size_t attribute(std::size_t p) const
	{
		p = name(p);
		if (p == npos) return npos;
		p = skipSpace(p);
		if (byte(p) != '=') return npos;
		p = skipSpace(p + 1);
		const char quote = static_cast<char>(byte(p));
		if (quote == '\'' || quote == '"')
		{
			p = textUpTo(p + 1, quote);
			return p == npos || p + 1 == s_.size() ? npos : p + 1;
		}
		for (; p < s_.size() && !isSpace(byte(p)) && byte(p) != '/' && byte(p) != '>'; ++p)
			if (byte(p) == '\'' || byte(p) == '"') return npos;
		return p == s_.size() ? npos : p;
	}

	/// TiXmlElement::Parse from its name: its attributes, then `/>`, or `>`
	/// and its value (the element is open until its end tag).
	std::size_t element(std::size_t p)
	{
		const std::size_t name_start = p;
		p = name(p);
		const std::string_view element_name = s_.substr(name_start, p - name_start);
		if (open_.size() + 1 > limit_)
		{
			too_deep_at_ = name_start - 1;
			too_deep_name_ = element_name;
			return npos;
		}
		while (p != npos && p < s_.size())
		{
			p = skipSpace(p);
			if (p == s_.size()) return npos;
			if (byte(p) == '/') return byte(p + 1) == '>' ? p + 2 : npos;
			if (byte(p) == '>')
			{
				open_.push_back(element_name);
				return p + 1;
			}
			p = attribute(p);
		}
		return npos;
	}

	/// TiXmlDeclaration::Parse after `<?xml`: its version, encoding and
	/// standalone attributes as attributes (a quoted '>' in them is theirs),
	/// anything else skipped to white space or '>'.
	std::size_t declaration(std::size_t p) const
	{
		while (p != npos && p < s_.size())
		{
			if (byte(p) == '>') return p + 1;
			p = skipSpace(p);
			if (p == s_.size()) return npos;
			if (atIgnoringCase(p, "version") || atIgnoringCase(p, "encoding") || atIgnoringCase(p, "standalone"))
				p = attribute(p);
			else
				while (p < s_.size() && byte(p) != '>' && !isSpace(byte(p))) ++p;
		}
		return npos;
	}

	std::string_view s_;
	std::vector<std::string_view> open_;
	std::size_t limit_ = 0, too_deep_at_ = npos;
	std::string_view too_deep_name_;
};

std::size_t lineAt(std::string_view text, std::size_t offset)
{
	return 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + offset, '\n'));
}
}  // namespace

void checkXmlNesting(std::string_view text, const std::string& file)
{
	// TinyXML reads valid UTF-8 as bytes, the markup's ASCII where it is;
	// some sequences it takes for spaces (U+FEFF, U+FFFE, U+FFFF), and a
	// broken one it skips by the length its first byte announces, past a '<'
	// or a quote. Then the walk would not read what it reads.
	const std::string_view xml = text.substr(0, text.find('\0'));
	std::size_t bad = firstInvalidUtf8(xml);
	for (const char* odd : {"\xEF\xBB\xBF", "\xEF\xBF\xBE", "\xEF\xBF\xBF"})
		bad = std::min(bad, xml.find(odd, std::string_view(odd) == "\xEF\xBB\xBF" ? 1 : 0));
	if (bad != std::string_view::npos)
		throw UrdfError(
			file, "document line " + std::to_string(lineAt(xml, bad)) + ", byte " + std::to_string(bad),
			printable(xml.substr(bad, 4)), "UTF-8 text without U+FEFF (but at the start), U+FFFE or U+FFFF");

	NestingWalk walk(xml);
	const std::size_t deep = walk.firstTooDeep(kMaxUrdfXmlDepth);
	if (deep == std::string_view::npos) return;
	throw UrdfError(
		file, "document line " + std::to_string(lineAt(xml, deep)) + " <" + std::string(walk.tooDeepElement()) + ">",
		"nested " + std::to_string(kMaxUrdfXmlDepth + 1) + " elements deep",
		"at most " + std::to_string(kMaxUrdfXmlDepth) +
			" nested elements (a URDF nests about 5; a deeper document overflows the XML parser's stack)");
}

}  // namespace tfservo::robot
