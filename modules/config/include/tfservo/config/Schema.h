#pragma once
/// One table per INI section: every key once, with the member it fills, its
/// unit conversion at the edge (degrees in the file, radians in the code),
/// its range or validator, its one-line doc and, for an enum, its word table
/// (tfservo/core/enum_names.h). Loading with strict validation, saving,
/// dumping, the effective configuration, the list of keys and the key tables
/// of the docs all come from that one table.
///
///   const Schema<GantryOptions>& schema = ...;
///   Schema<GantryOptions> s("robot");
///   s.vector<6>("q_min", field(&GantryOptions::limits, &JointLimits::q_min),
///               "lower joint limits", units::joints);
///   s.check("q_max", [](const GantryOptions& o) -> std::optional<std::string> {...});
///
/// The option structs stay plain (no MRPT type); Loadable<T>
/// (tfservo/config/Loadable.h) gives them MRPT's CLoadableOptions interface.
/// Keys are read in table order and a check runs where it stands, after the
/// keys before it: the first error of a file is the one a user meets first.

#include <tfservo/config/readers.h>
#include <tfservo/core/enum_names.h>

#include <mrpt/config/CConfigFileBase.h>
#include <mrpt/config/CConfigFileMemory.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace tfservo::config
{
/// How a value is written in the file: the unit's name (docs, comments) and
/// whether the file holds degrees where the code holds radians.
struct Unit
{
	const char* name = "";
	bool degrees = false;
	/// The file writes a fraction in percent.
	bool percent = false;

	double toSI(double file_value) const
	{
		return degrees ? radiansFromDegrees(file_value) : percent ? file_value / 100 : file_value;
	}
	double fromSI(double si) const { return degrees ? degreesFromRadians(si) : percent ? si * 100 : si; }
};

namespace units
{
inline constexpr Unit m{"m"}, m_per_s{"m/s"}, m_per_s2{"m/s^2"}, s{"s"}, per_s{"1/s"}, px{"px"}, hz{"Hz"}, kg{"kg"},
	grey{"grey level"}, deg{"deg", true}, deg_per_s{"deg/s", true}, deg_per_s2{"deg/s^2", true},
	percent{"%", false, true};
/// The paper's joint vectors: q1..q3 prismatic, q4..q6 revolute.
inline constexpr std::array<Unit, 6> joints{m, m, m, deg, deg, deg};
inline constexpr std::array<Unit, 6> joint_rates{m_per_s, m_per_s, m_per_s, deg_per_s, deg_per_s, deg_per_s};
inline constexpr std::array<Unit, 3> metres3{m, m, m};
inline constexpr std::array<Unit, 3> degrees3{deg, deg, deg};
/// x y z (m), yaw pitch roll (deg).
inline constexpr std::array<Unit, 6> pose{m, m, m, deg, deg, deg};
}  // namespace units

/// A member of a member ...: field(&A::limits, &JointLimits::q_min) reaches
/// a.limits.q_min, const or not.
template <class... Members>
constexpr auto field(Members... members)
{
	return [=](auto& object) -> auto& { return (object.*....*members); };
}

/// One key as the docs and `--list-keys` show it.
struct KeyDoc
{
	std::string key;
	std::string default_value;	///< as written in the file
	std::string unit;
	std::string accepted;  ///< what a value must be
	std::string doc;
};

/// Every element of a vector within `range`; `expected` says so in words.
struct ElementRule
{
	Range range;
	std::string expected;
};

template <class T>
class Schema
{
   public:
	/// Reads the key (if present) into the options; throws ConfigError.
	using Read = std::function<void(T&, const mrpt::config::CConfigFileBase&, const std::string& section)>;
	/// The key's value as the file writes it.
	using Write = std::function<std::string(const T&)>;
	/// The expectation a set of options violates, or nullopt.
	using Violation = std::function<std::optional<std::string>(const T&)>;

	explicit Schema(std::string section) : section_(std::move(section)) {}

	const std::string& section() const { return section_; }

	template <class Get>
	Schema& number(std::string key, Get get, std::string doc, Range range = {}, Unit unit = {})
	{
		const std::string k = key;
		return add(
			{std::move(key), unit.name, range.describe(), std::move(doc),
			 [=](T& o, const auto& src, const std::string& section) {
				 double& v = get(o);
				 v = unit.toSI(readDouble(src, section, k, unit.fromSI(v), range));
			 },
			 [=](const T& o) { return formatDouble(unit.fromSI(get(o))); }});
	}

	/// An int or std::uint64_t member: the range is cut to what the member
	/// holds, so that every value converts and the message names the limit.
	template <class Get>
	Schema& integer(std::string key, Get get, std::string doc, Range range = {})
	{
		using V = std::decay_t<std::invoke_result_t<Get, T&>>;
		const Range r = range.intersection(Range::integers<V>());
		const std::string k = key;
		return add(
			{std::move(key), "", r.describeInteger(), std::move(doc),
			 [=](T& o, const auto& src, const std::string& section) {
				 auto& v = get(o);
				 v = static_cast<V>(readInt(src, section, k, static_cast<int>(v), r));
			 },
			 [=](const T& o) { return std::to_string(get(o)); }});
	}

	template <class Get>
	Schema& flag(std::string key, Get get, std::string doc)
	{
		const std::string k = key;
		return add(
			{std::move(key), "", "true | false", std::move(doc),
			 [=](T& o, const auto& src, const std::string& section) {
				 bool& v = get(o);
				 v = readBool(src, section, k, v);
			 },
			 [=](const T& o) { return std::string(get(o) ? "true" : "false"); }});
	}

	/// An enum member: its words from its enumNames table.
	template <class Get>
	Schema& choice(std::string key, Get get, std::string doc)
	{
		using E = std::decay_t<std::invoke_result_t<Get, T&>>;
		return choice<E>(
			std::move(key), [get](const T& o) { return get(o); }, [get](T& o, const E& v) { get(o) = v; },
			std::move(doc));
	}

	/// A choice that is no one member (a word that sets several): `get`
	/// gives the options' value, `set` applies one; the words are those of
	/// E's enumNames table.
	template <class E, class Get, class Set>
	Schema& choice(std::string key, Get get, Set set, std::string doc)
	{
		const std::string k = key;
		return add(
			{std::move(key), "", enumChoices<E>(), std::move(doc),
			 [=](T& o, const auto& src, const std::string& section) {
				 const auto text = rawValue(src, section, k);
				 if (!text) return;
				 const auto v = fromString<E>(*text);
				 if (!v) throw ConfigError(sourceName(src), section, k, *text, "one of " + enumChoices<E>());
				 set(o, *v);
			 },
			 [=](const T& o) { return std::string(toString(get(o))); }, true});
	}

	/// A string member; `valid` (if set) accepts it, `expected` says what
	/// it must be.
	template <class Get>
	Schema& text(
		std::string key, Get get, std::string doc, std::function<bool(const std::string&)> valid = {},
		std::string expected = "text")
	{
		const std::string k = key;
		return add(
			{std::move(key), "", expected, std::move(doc),
			 [=](T& o, const auto& src, const std::string& section) {
				 const auto text = rawValue(src, section, k);
				 if (!text) return;
				 if (valid && !valid(*text)) throw ConfigError(sourceName(src), section, k, *text, expected);
				 get(o) = *text;
			 },
			 [=](const T& o) { return std::string(get(o)); }});
	}

	/// A fixed-size Eigen vector member, in SI; the file writes it in
	/// `file_units` element by element.
	template <int N, class Get>
	Schema& vector(
		std::string key, Get get, std::string doc, const std::array<Unit, N>& file_units, ElementRule rule = {})
	{
		std::string unit_names;
		for (const Unit& u : file_units) unit_names += (unit_names.empty() ? "" : " ") + std::string(u.name);
		const bool same_unit = std::all_of(file_units.begin(), file_units.end(), [&](const Unit& u) {
			return std::string(u.name) == file_units[0].name;
		});
		const std::string k = key;
		return add(
			{std::move(key), same_unit ? file_units[0].name : unit_names,
			 rule.expected.empty() ? std::to_string(N) + " numbers" : rule.expected, std::move(doc),
			 [=](T& o, const auto& src, const std::string& section) {
				 auto& v = get(o);
				 const auto file = readFixedVector<N>(src, section, k, toFile<N>(v, file_units));
				 for (int i = 0; i < N; ++i)
					 if (!rule.range.contains(file[i]))
						 throw ConfigError(
							 sourceName(src), section, k, rawValue(src, section, k).value_or(""), rule.expected);
				 for (int i = 0; i < N; ++i) v[i] = file_units[i].toSI(file[i]);
			 },
			 [=](const T& o) { return formatVector<N>(toFile<N>(get(o), file_units)); }});
	}

	/// Any other shape of value: `read` parses the key's text (present
	/// keys only) and throws ConfigError with `accepted` on bad text.
	Schema& custom(
		std::string key, std::string unit, std::string accepted, std::string doc,
		std::function<void(T&, const std::string& text)> parse, Write write)
	{
		const std::string k = key;
		return add(
			{std::move(key), std::move(unit), accepted, std::move(doc),
			 [=](T& o, const auto& src, const std::string& section) {
				 const auto text = rawValue(src, section, k);
				 if (!text) return;
				 try
				 {
					 parse(o, *text);
				 }
				 catch (const InvalidValue& e)
				 {
					 throw ConfigError(sourceName(src), section, k, *text, e.expected.empty() ? accepted : e.expected);
				 }
			 },
			 std::move(write)});
	}

	/// A step that completes the options from the keys read before it (a
	/// file they name, the defaults of the keys after it); not a key. It
	/// throws ConfigError itself.
	Schema& derive(Read complete)
	{
		Step step;
		step.read = std::move(complete);
		step.derived = true;
		steps_.push_back(std::move(step));
		return *this;
	}

	/// A rule over several keys, checked where it stands in the table: when
	/// `violation` returns an expectation, the error names `key` (its text,
	/// or its default value when the file does not set it).
	Schema& check(std::string key, Violation violation) { return check(std::move(key), std::move(violation), {}); }

	/// The file must set `key` (declared before it): ConfigError "missing,
	/// expected `expected`" otherwise.
	Schema& require(std::string key, std::string expected) { return check(std::move(key), {}, std::move(expected)); }

	/// Reads [section] into `options`: keys absent from the file keep the
	/// value `options` has. Unknown keys (but those `also_known` accepts),
	/// bad values and broken rules throw ConfigError; `options` is
	/// unchanged then.
	void load(
		T& options, const mrpt::config::CConfigFileBase& source, const std::string& section,
		const std::function<bool(const std::string&)>& also_known = {}) const
	{
		requireKnownKeys(source, section, keys(), also_known);
		T o = options;
		for (const Step& step : steps_)
		{
			if (step.read)
			{
				step.read(o, source, section);
				continue;
			}
			if (!step.violation)
			{
				if (!rawValue(source, section, step.key))
					throw ConfigError(sourceName(source), section, step.key, "", step.accepted);
				continue;
			}
			if (const auto expected = step.violation(o))
			{
				const auto text = rawValue(source, section, step.key);
				throw ConfigError(
					sourceName(source), section, step.key, text ? *text : entry(step.key).write(o) + " (default)",
					*expected);
			}
		}
		options = std::move(o);
	}
	void load(T& options, const mrpt::config::CConfigFileBase& source) const { load(options, source, section_); }

	/// Every key, defaults included, with its doc as the comment: reloading
	/// the result gives back the same options, bit for bit.
	void save(const T& options, mrpt::config::CConfigFileBase& target, const std::string& section) const
	{
		for (const Step& step : steps_)
			if (step.read && !step.derived)
			{
				std::string comment = step.doc;
				if (!step.unit.empty()) comment += " (" + step.unit + ")";
				if (step.lists_choices) comment += ": " + step.accepted;
				writeValue(target, section, step.key, step.write(options), comment);
			}
	}

	/// The INI text of `options` as [section].
	std::string text(const T& options, const std::string& section) const
	{
		mrpt::config::CConfigFileMemory mem;
		save(options, mem, section);
		return mem.getContent();
	}
	std::string text(const T& options) const { return text(options, section_); }

	/// One key's value as the file writes it; nullopt for a key it lacks.
	std::optional<std::string> value(const T& options, const std::string& key) const
	{
		for (const Step& step : steps_)
			if (step.read && !step.derived && step.key == key) return step.write(options);
		return std::nullopt;
	}

	std::vector<std::string> keys() const
	{
		std::vector<std::string> k;
		for (const Step& step : steps_)
			if (step.read && !step.derived) k.push_back(step.key);
		return k;
	}

	/// The keys with the defaults of a default-constructed T.
	std::vector<KeyDoc> docs() const
	{
		const T defaults{};
		std::vector<KeyDoc> d;
		for (const Step& step : steps_)
			if (step.read && !step.derived)
				d.push_back({step.key, step.write(defaults), step.unit, step.accepted, step.doc});
		return d;
	}

	/// Thrown by a custom parser: the value is bad; `expected` (if not
	/// empty) replaces the entry's accepted text in the message.
	struct InvalidValue
	{
		std::string expected;
	};

   private:
	struct Step
	{
		std::string key, unit, accepted, doc;
		bool lists_choices = false;	 ///< an enum: its words go in the saved comment
		bool derived = false;  ///< derive(): a step, not a key
		Read read;	///< empty for a check
		Write write;
		Violation violation;
	};

	struct EntryParts
	{
		std::string key, unit, accepted, doc;
		Read read;
		Write write;
		bool lists_choices = false;
	};

	Schema& add(EntryParts parts)
	{
		Step step;
		step.key = std::move(parts.key);
		step.unit = std::move(parts.unit);
		step.accepted = std::move(parts.accepted);
		step.doc = std::move(parts.doc);
		step.read = std::move(parts.read);
		step.write = std::move(parts.write);
		step.lists_choices = parts.lists_choices;
		steps_.push_back(std::move(step));
		return *this;
	}

	/// A rule step; with no `violation`, a required key (`missing` says
	/// what it must be).
	Schema& check(std::string key, Violation violation, std::string missing)
	{
		Step step;
		step.key = std::move(key);
		step.violation = std::move(violation);
		step.accepted = std::move(missing);
		steps_.push_back(std::move(step));
		return *this;
	}

	const Step& entry(const std::string& key) const
	{
		for (const Step& step : steps_)
			if (step.read && !step.derived && step.key == key) return step;
		throw std::logic_error("Schema [" + section_ + "]: a check names the unknown key " + key);
	}

	template <int N, class V>
	static Eigen::Matrix<double, N, 1> toFile(const V& si, const std::array<Unit, N>& file_units)
	{
		Eigen::Matrix<double, N, 1> file;
		for (int i = 0; i < N; ++i) file[i] = file_units[i].fromSI(si[i]);
		return file;
	}

	std::string section_;
	std::vector<Step> steps_;
};

/// A section's one schema: `describe(s)` adds its keys at the first use
/// (once, thread-safe as any function-local static).
template <class T, class Describe>
const Schema<T>& schemaOnce(std::string section, Describe describe)
{
	static const Schema<T> schema = [&] {
		Schema<T> s(std::move(section));
		describe(s);
		return s;
	}();
	return schema;
}

}  // namespace tfservo::config
