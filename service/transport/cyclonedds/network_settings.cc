#include "service/transport/cyclonedds/network_settings.h"

#include <cctype>
#include <fstream>
#include <map>
#include <sstream>

namespace placegraph::transport::cyclonedds {
namespace {

std::string Lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

std::string Trim(const std::string& text) {
  const size_t first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t\r\n") - first + 1);
}

struct Tag {
  std::string name;  // lower case, without a namespace prefix
  std::map<std::string, std::string> attributes;  // lower-case names
  bool closing = false;
  bool self_closing = false;
};

Status Malformed(const std::string& source, const std::string& what) {
  return FailedPrecondition("Cyclone DDS configuration " + source + " is not well-formed XML: " +
                            what);
}

// Parses the inside of "<...>" (without the brackets).
Tag ParseTag(std::string body) {
  Tag tag;
  if (!body.empty() && body.front() == '/') {
    tag.closing = true;
    body.erase(0, 1);
  }
  if (!body.empty() && body.back() == '/') {
    tag.self_closing = true;
    body.pop_back();
  }
  size_t pos = body.find_first_of(" \t\r\n");
  tag.name = Lower(body.substr(0, pos));
  if (size_t colon = tag.name.find(':'); colon != std::string::npos) tag.name.erase(0, colon + 1);
  while (pos != std::string::npos && pos < body.size()) {
    const size_t name_start = body.find_first_not_of(" \t\r\n", pos);
    if (name_start == std::string::npos) break;
    const size_t equals = body.find('=', name_start);
    if (equals == std::string::npos) break;
    const size_t quote = body.find_first_of("\"'", equals);
    if (quote == std::string::npos) break;
    const size_t end = body.find(body[quote], quote + 1);
    if (end == std::string::npos) break;
    tag.attributes[Lower(Trim(body.substr(name_start, equals - name_start)))] =
        body.substr(quote + 1, end - quote - 1);
    pos = end + 1;
  }
  return tag;
}

struct Open {
  std::string name;
  bool applies;          // inside no <Domain> of another id
  size_t content_start;  // just after the opening tag
};

void OnElement(const Tag& tag, const std::string& text, NetworkSettings& out) {
  auto attribute = [&](const char* name) {
    auto it = tag.attributes.find(name);
    return it == tag.attributes.end() ? std::string() : it->second;
  };
  if (tag.name == "networkinterface") {
    out.interfaces.push_back(
        {attribute("name"), attribute("address"), Lower(attribute("autodetermine")) == "true"});
  } else if (tag.name == "networkinterfaceaddress") {
    out.interfaces.push_back({Trim(text), "", Lower(Trim(text)) == "auto"});
  } else if (tag.name == "allowmulticast") {
    out.allow_multicast = Trim(text);
  } else if (tag.name == "peer") {
    out.peers.push_back(attribute("address"));
  }
}

Status Scan(const std::string& xml, const std::string& source, int domain_id,
            NetworkSettings& out) {
  std::vector<std::pair<Open, Tag>> stack;
  size_t pos = 0;
  while ((pos = xml.find('<', pos)) != std::string::npos) {
    if (xml.compare(pos, 4, "<!--") == 0) {
      const size_t end = xml.find("-->", pos);
      if (end == std::string::npos) return Malformed(source, "unterminated comment");
      pos = end + 3;
      continue;
    }
    const size_t end = xml.find('>', pos);
    if (end == std::string::npos) return Malformed(source, "unterminated tag");
    const std::string body = xml.substr(pos + 1, end - pos - 1);
    const size_t tag_start = pos;
    pos = end + 1;
    if (body.empty() || body.front() == '?' || body.front() == '!') continue;  // <?xml ?>, DOCTYPE
    Tag tag = ParseTag(body);
    if (tag.closing) {
      if (stack.empty() || stack.back().first.name != tag.name) {
        return Malformed(source, "unexpected </" + tag.name + ">");
      }
      const auto& [open, opening_tag] = stack.back();
      if (open.applies) {
        OnElement(opening_tag, xml.substr(open.content_start, tag_start - open.content_start), out);
      }
      stack.pop_back();
      continue;
    }
    bool applies = stack.empty() || stack.back().first.applies;
    if (tag.name == "domain") {
      auto id = tag.attributes.find("id");
      applies = applies && (id == tag.attributes.end() || Lower(id->second) == "any" ||
                            id->second == std::to_string(domain_id));
    }
    if (tag.self_closing) {
      if (applies) OnElement(tag, "", out);
      continue;
    }
    stack.push_back({Open{tag.name, applies, pos}, std::move(tag)});
  }
  if (!stack.empty()) return Malformed(source, "<" + stack.back().first.name + "> is never closed");
  return Status::Ok();
}

}  // namespace

Result<NetworkSettings> ReadNetworkSettings(const std::string& uri, int domain_id) {
  NetworkSettings settings;
  const std::string trimmed = Trim(uri);
  if (!trimmed.empty() && trimmed.front() == '<') {
    if (Status s = Scan(trimmed, "given inline", domain_id, settings); !s.ok()) return s;
    return settings;
  }
  std::stringstream list(trimmed);
  std::string item;
  while (std::getline(list, item, ',')) {
    std::string path = Trim(item);
    if (path.empty()) continue;
    if (path.rfind("file://", 0) == 0) path.erase(0, 7);
    std::ifstream file(path);
    if (!file) return FailedPrecondition("cannot read the Cyclone DDS configuration file " + path);
    std::stringstream contents;
    contents << file.rdbuf();
    if (Status s = Scan(contents.str(), path, domain_id, settings); !s.ok()) return s;
  }
  return settings;
}

}  // namespace placegraph::transport::cyclonedds
