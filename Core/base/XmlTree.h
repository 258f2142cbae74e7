// A small, strict XML parser for data files (no external libraries): elements, attributes,
// character data (entities and character references decoded, CDATA sections), comments,
// processing instructions and the XML declaration. DTDs are rejected (no entity expansion),
// input must be UTF-8, and nesting depth and size are bounded, so any byte string either
// parses or throws one std::runtime_error "line N: <problem>" — it never crashes or hangs.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace pillow
{

struct XmlElement
{
  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes; // in document order, unique names
  std::string text;                 // all character data directly inside, concatenated
  std::vector<XmlElement> children; // child elements in document order
  int line = 0;                     // line of the start tag (1-based)

  /// The value of an attribute, or nullptr when absent.
  const std::string* attribute(const std::string& key) const;
  /// Child elements with the given name, in document order.
  std::vector<const XmlElement*> childrenNamed(const std::string& childName) const;
};

struct XmlLimits
{
  std::size_t maxBytes = std::size_t(1) << 30; // whole document
  int maxDepth = 64;                           // element nesting
  std::size_t maxElements = 10000000;          // element count
};

/// Parses a whole document and returns its root element. Throws std::runtime_error with a
/// one-line message "line N: ..." on any deviation from well-formed XML 1.0 (minus DTDs).
XmlElement parseXml(const std::string& text, const XmlLimits& limits = {});

/// Escapes &, <, >, " and ' for use in text or attribute values.
std::string escapeXml(const std::string& s);

} // namespace pillow
