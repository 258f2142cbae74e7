#include "base/XmlTree.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>

namespace pillow
{

const std::string* XmlElement::attribute(const std::string& key) const
{
  for (const auto& a : attributes)
    if (a.first == key)
      return &a.second;
  return nullptr;
}

std::vector<const XmlElement*> XmlElement::childrenNamed(const std::string& childName) const
{
  std::vector<const XmlElement*> out;
  for (const auto& c : children)
    if (c.name == childName)
      out.push_back(&c);
  return out;
}

std::string escapeXml(const std::string& s)
{
  std::string out;
  out.reserve(s.size());
  for (char c : s)
    switch (c)
    {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  return out;
}

namespace
{

bool isSpace(char c)
{
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

bool isNameStart(char c)
{
  const auto u = static_cast<unsigned char>(c);
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_' || c == ':' || u >= 0x80;
}

bool isNameChar(char c)
{
  return isNameStart(c) || (c >= '0' && c <= '9') || c == '-' || c == '.';
}

void appendUtf8(std::string& out, std::uint32_t cp)
{
  if (cp < 0x80)
    out += static_cast<char>(cp);
  else if (cp < 0x800)
  {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
  else if (cp < 0x10000)
  {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
  else
  {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

// Code points XML 1.0 allows in a document (production [2] Char).
bool isXmlChar(std::uint32_t cp)
{
  return cp == 0x9 || cp == 0xA || cp == 0xD || (cp >= 0x20 && cp <= 0xD7FF) ||
    (cp >= 0xE000 && cp <= 0xFFFD) || (cp >= 0x10000 && cp <= 0x10FFFF);
}

class Parser
{
public:
  Parser(const std::string& text, const XmlLimits& limits)
    : s_(text)
    , limits_(limits)
  {
    for (std::size_t i = 0; i < s_.size(); ++i)
      if (s_[i] == '\n')
        newlines_.push_back(i);
  }

  XmlElement document()
  {
    if (s_.size() > limits_.maxBytes)
      fail(0, "document larger than " + std::to_string(limits_.maxBytes) + " bytes");
    checkEncoding();
    if (startsWith("\xEF\xBB\xBF"))
      pos_ = 3; // UTF-8 byte order mark
    bool sawDeclaration = false;
    // Prolog. The XML declaration is accepted after leading comments because G+Smo's own
    // data files (e.g. filedata/volumes/fichera.xml) are written that way.
    for (;;)
    {
      skipSpace();
      if (atEnd())
        fail(pos_, "no root element (empty document)");
      if (startsWith("<!--"))
        comment();
      else if (startsWith("<?"))
      {
        if (processingInstruction())
        {
          if (sawDeclaration)
            fail(pos_, "second XML declaration");
          sawDeclaration = true;
        }
      }
      else if (startsWith("<!DOCTYPE"))
        fail(pos_, "document type declarations (DTD) are not supported");
      else if (startsWith("<"))
        break;
      else
        fail(pos_, "text before the root element");
    }
    XmlElement root = element(1);
    for (;;)
    {
      skipSpace();
      if (atEnd())
        break;
      if (startsWith("<!--"))
        comment();
      else if (startsWith("<?"))
      {
        if (processingInstruction())
          fail(pos_, "XML declaration after the root element");
      }
      else if (startsWith("<"))
        fail(pos_, "second root element (a document has exactly one)");
      else
        fail(pos_, "text after the root element");
    }
    return root;
  }

private:
  const std::string& s_;
  const XmlLimits& limits_;
  std::size_t pos_ = 0;
  std::size_t elements_ = 0;
  std::vector<std::size_t> newlines_;

  [[noreturn]] void fail(std::size_t at, const std::string& what) const
  {
    throw std::runtime_error("line " + std::to_string(lineOf(at)) + ": " + what);
  }

  int lineOf(std::size_t at) const
  {
    return 1 + static_cast<int>(std::lower_bound(newlines_.begin(), newlines_.end(), at) -
                 newlines_.begin());
  }

  bool atEnd() const { return pos_ >= s_.size(); }
  bool startsWith(const char* lit) const
  {
    const std::size_t n = std::char_traits<char>::length(lit);
    return pos_ + n <= s_.size() && s_.compare(pos_, n, lit) == 0;
  }
  void skipSpace()
  {
    while (!atEnd() && isSpace(s_[pos_]))
      ++pos_;
  }

  // Valid UTF-8 made of XML characters only: binary garbage fails here with its line.
  void checkEncoding() const
  {
    std::size_t i = 0;
    while (i < s_.size())
    {
      const auto b = static_cast<unsigned char>(s_[i]);
      if (b >= 0x20 && b < 0x80)
      {
        ++i; // printable ASCII, the common case
        continue;
      }
      int len = 1;
      std::uint32_t cp = b;
      if (b >= 0x80)
      {
        if (b >= 0xC2 && b <= 0xDF)
          len = 2, cp = b & 0x1F;
        else if (b >= 0xE0 && b <= 0xEF)
          len = 3, cp = b & 0x0F;
        else if (b >= 0xF0 && b <= 0xF4)
          len = 4, cp = b & 0x07;
        else
          fail(i, "invalid UTF-8 byte 0x" + hex(b));
        if (i + len > s_.size())
          fail(i, "truncated UTF-8 sequence");
        for (int k = 1; k < len; ++k)
        {
          const auto c = static_cast<unsigned char>(s_[i + k]);
          if ((c & 0xC0) != 0x80)
            fail(i, "invalid UTF-8 sequence");
          cp = (cp << 6) | (c & 0x3F);
        }
        const std::uint32_t minimum[5] = { 0, 0, 0x80, 0x800, 0x10000 };
        if (cp < minimum[len])
          fail(i, "overlong UTF-8 sequence");
      }
      if (!isXmlChar(cp))
        fail(i, "character U+" + hex(cp) + " is not allowed in XML");
      i += len;
    }
  }

  static std::string hex(std::uint32_t v)
  {
    static const char* digits = "0123456789ABCDEF";
    std::string out;
    do
    {
      out.insert(out.begin(), digits[v & 0xF]);
      v >>= 4;
    } while (v);
    if (out.size() < 2)
      out.insert(out.begin(), '0');
    return out;
  }

  void expect(char c, const char* context)
  {
    if (atEnd())
      fail(pos_, std::string("unexpected end of document, expected '") + c + "' " + context);
    if (s_[pos_] != c)
      fail(pos_, std::string("expected '") + c + "' " + context + ", found '" + s_[pos_] + "'");
    ++pos_;
  }

  std::string name(const char* what)
  {
    if (atEnd() || !isNameStart(s_[pos_]))
      fail(pos_, std::string("expected ") + what);
    const std::size_t b = pos_;
    while (!atEnd() && isNameChar(s_[pos_]))
      ++pos_;
    return s_.substr(b, pos_ - b);
  }

  void comment()
  {
    const std::size_t b = pos_;
    const std::size_t e = s_.find("-->", pos_ + 4);
    if (e == std::string::npos)
      fail(b, "comment not closed (missing '-->')");
    pos_ = e + 3;
  }

  // Skips <?target ...?>; returns true when it was the XML declaration.
  bool processingInstruction()
  {
    const std::size_t b = pos_;
    pos_ += 2;
    const std::string target = name("a processing-instruction target after '<?'");
    const std::size_t e = s_.find("?>", pos_);
    if (e == std::string::npos)
      fail(b, "processing instruction <?" + target + " not closed (missing '?>')");
    if (e > pos_ && !isSpace(s_[pos_]))
      fail(pos_, "expected white space after <?" + target);
    pos_ = e + 2;
    std::string lower = target;
    std::transform(lower.begin(), lower.end(), lower.begin(),
      [](char c) { return c >= 'A' && c <= 'Z' ? char(c - 'A' + 'a') : c; });
    if (lower == "xml" && target != "xml")
      fail(b, "reserved processing-instruction target '" + target + "'");
    return target == "xml";
  }

  // Decodes the reference starting at '&' and appends it to out.
  void reference(std::string& out)
  {
    const std::size_t b = pos_;
    const std::size_t e = s_.find(';', pos_);
    if (e == std::string::npos || e - b > 12)
      fail(b, "'&' not starting an entity or character reference (write &amp;)");
    const std::string ref = s_.substr(b + 1, e - b - 1);
    pos_ = e + 1;
    if (ref == "lt")
      out += '<';
    else if (ref == "gt")
      out += '>';
    else if (ref == "amp")
      out += '&';
    else if (ref == "quot")
      out += '"';
    else if (ref == "apos")
      out += '\'';
    else if (ref.size() >= 2 && ref[0] == '#')
    {
      const bool isHex = ref[1] == 'x';
      const std::size_t first = isHex ? 2 : 1;
      if (first >= ref.size())
        fail(b, "empty character reference &" + ref + ";");
      std::uint32_t cp = 0;
      for (std::size_t i = first; i < ref.size(); ++i)
      {
        const char c = ref[i];
        int digit = -1;
        if (c >= '0' && c <= '9')
          digit = c - '0';
        else if (isHex && c >= 'a' && c <= 'f')
          digit = c - 'a' + 10;
        else if (isHex && c >= 'A' && c <= 'F')
          digit = c - 'A' + 10;
        if (digit < 0)
          fail(b, "malformed character reference &" + ref + ";");
        cp = cp * (isHex ? 16 : 10) + static_cast<std::uint32_t>(digit);
        if (cp > 0x10FFFF)
          fail(b, "character reference &" + ref + "; out of range");
      }
      if (!isXmlChar(cp))
        fail(b, "character reference &" + ref + "; is not an XML character");
      appendUtf8(out, cp);
    }
    else
      fail(b, "unknown entity &" + ref + "; (only lt, gt, amp, quot, apos are defined)");
  }

  std::string attributeValue(const std::string& elementName, const std::string& attrName)
  {
    if (atEnd() || (s_[pos_] != '"' && s_[pos_] != '\''))
      fail(pos_, "expected a quoted value for attribute '" + attrName + "' of <" + elementName + ">");
    const char quote = s_[pos_++];
    const std::size_t b = pos_;
    std::string value;
    for (;;)
    {
      if (atEnd())
        fail(b, "value of attribute '" + attrName + "' of <" + elementName + "> not closed");
      const char c = s_[pos_];
      if (c == quote)
        break;
      if (c == '<')
        fail(pos_, "'<' inside the value of attribute '" + attrName + "'");
      if (c == '&')
        reference(value);
      else
      {
        value += isSpace(c) ? ' ' : c; // attribute-value normalization (XML 1.0 §3.3.3)
        ++pos_;
      }
    }
    ++pos_;
    return value;
  }

  XmlElement element(int depth)
  {
    if (depth > limits_.maxDepth)
      fail(pos_, "elements nested deeper than " + std::to_string(limits_.maxDepth) + " levels");
    if (++elements_ > limits_.maxElements)
      fail(pos_, "more than " + std::to_string(limits_.maxElements) + " elements");
    XmlElement el;
    el.line = lineOf(pos_);
    expect('<', "to start an element");
    el.name = name("an element name after '<'");
    for (;;)
    {
      const std::size_t before = pos_;
      skipSpace();
      if (atEnd())
        fail(pos_, "start tag <" + el.name + "> not closed");
      if (startsWith("/>"))
      {
        pos_ += 2;
        return el;
      }
      if (s_[pos_] == '>')
      {
        ++pos_;
        break;
      }
      if (pos_ == before)
        fail(pos_, "expected white space, '>' or '/>' in start tag <" + el.name + ">");
      std::string key = name(("an attribute name in <" + el.name + ">").c_str());
      skipSpace();
      expect('=', ("after attribute '" + key + "' of <" + el.name + ">").c_str());
      skipSpace();
      std::string value = attributeValue(el.name, key);
      if (el.attribute(key))
        fail(pos_, "attribute '" + key + "' given twice in <" + el.name + ">");
      el.attributes.emplace_back(std::move(key), std::move(value));
    }
    content(el, depth);
    return el;
  }

  void content(XmlElement& el, int depth)
  {
    for (;;)
    {
      if (atEnd())
        fail(pos_, "unexpected end of document inside <" + el.name + "> (opened on line " +
            std::to_string(el.line) + ")");
      const char c = s_[pos_];
      if (c == '<')
      {
        if (startsWith("</"))
        {
          const std::size_t b = pos_;
          pos_ += 2;
          const std::string closing = name("an element name after '</'");
          if (closing != el.name)
            fail(b, "end tag </" + closing + "> does not match <" + el.name + "> (opened on line " +
                std::to_string(el.line) + ")");
          skipSpace();
          expect('>', ("to close </" + closing + ">").c_str());
          return;
        }
        if (startsWith("<!--"))
          comment();
        else if (startsWith("<![CDATA["))
        {
          const std::size_t e = s_.find("]]>", pos_ + 9);
          if (e == std::string::npos)
            fail(pos_, "CDATA section not closed (missing ']]>')");
          el.text.append(s_, pos_ + 9, e - pos_ - 9);
          pos_ = e + 3;
        }
        else if (startsWith("<!"))
          fail(pos_, "markup declarations are not allowed inside elements");
        else if (startsWith("<?"))
        {
          if (processingInstruction())
            fail(pos_, "XML declaration inside an element");
        }
        else
          el.children.push_back(element(depth + 1));
      }
      else if (c == '&')
        reference(el.text);
      else if (startsWith("]]>"))
        fail(pos_, "']]>' is not allowed in character data");
      else
      {
        // A run of plain character data, appended at once.
        std::size_t e = pos_ + 1;
        while (e < s_.size() && s_[e] != '<' && s_[e] != '&' && s_[e] != ']')
          ++e;
        el.text.append(s_, pos_, e - pos_);
        pos_ = e;
      }
    }
  }
};

} // namespace

XmlElement parseXml(const std::string& text, const XmlLimits& limits)
{
  return Parser(text, limits).document();
}

} // namespace pillow
