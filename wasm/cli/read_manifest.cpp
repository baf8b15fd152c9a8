#include "cli/read_manifest.h"

#include "core/io/text.h"

namespace keypose::cli {
namespace {

std::string extension_lower(const std::string& name) {
  const auto dot = name.find_last_of('.');
  const auto slash = name.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  return to_lower(name.substr(dot + 1));
}

Error bad(const std::string& name, int line, const std::string& what) {
  return make_error(ErrorCode::kMalformedFile, name + " line " + std::to_string(line) + ": " + what);
}

// RFC 4180 records: fields separated by commas, quoted fields may hold commas, quotes ("") and line breaks.
Result<std::vector<std::pair<int, std::vector<std::string>>>> csv_records(const std::string& text,
                                                                          const std::string& name) {
  std::vector<std::pair<int, std::vector<std::string>>> records;
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false, any = false;
  int line = 1, record_line = 1;
  auto end_record = [&] {
    if (any || !field.empty() || !fields.empty()) {
      fields.push_back(field);
      records.emplace_back(record_line, fields);
    }
    fields.clear();
    field.clear();
    any = false;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        if (c == '\n') ++line;
        field += c;
      }
    } else if (c == '"') {
      quoted = any = true;
    } else if (c == ',') {
      fields.push_back(field);
      field.clear();
      any = true;
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      end_record();
      record_line = ++line;
    } else {
      field += c;
    }
  }
  if (quoted) return bad(name, record_line, "a quoted field is not closed");
  end_record();
  return records;
}

Result<std::vector<ManifestEntry>> read_csv_manifest(const std::string& text, const std::string& name) {
  auto records = csv_records(text, name);
  if (!records) return records.error();
  std::vector<ManifestEntry> out;
  if (records->empty()) return out;
  std::vector<std::string> header;
  for (const std::string& h : records->front().second) header.push_back(to_lower(trim(h)));
  int path_column = -1, music_column = -1;
  for (std::size_t c = 0; c < header.size(); ++c) {
    if (header[c] == "path") path_column = static_cast<int>(c);
    if (header[c] == "music") music_column = static_cast<int>(c);
  }
  if (path_column < 0) return bad(name, 1, "the header has no 'path' column");
  for (std::size_t r = 1; r < records->size(); ++r) {
    const auto& [line, fields] = (*records)[r];
    if (fields.size() == 1 && trim(fields[0]).empty()) continue;
    if (fields.size() > header.size())
      return bad(
          name, line,
          std::to_string(fields.size()) + " fields but the header names " + std::to_string(header.size()));
    ManifestEntry entry;
    entry.line = line;
    for (std::size_t c = 0; c < fields.size(); ++c) {
      const std::string value(trim(fields[c]));
      if (static_cast<int>(c) == path_column)
        entry.path = value;
      else if (static_cast<int>(c) == music_column) {
        if (!value.empty()) entry.music = value;
      } else if (!value.empty() && !header[c].empty()) {
        entry.metadata[header[c]] = value;
      }
    }
    if (entry.path.empty()) return bad(name, line, "the path is empty");
    out.push_back(std::move(entry));
  }
  return out;
}

Result<std::vector<ManifestEntry>> read_json_lines_manifest(const std::string& text,
                                                            const std::string& name) {
  std::vector<ManifestEntry> out;
  int line = 0;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string content(trim(std::string_view(text).substr(start, end - start)));
    ++line;
    start = end + 1;
    if (content.empty()) continue;
    const nlohmann::json doc = nlohmann::json::parse(content, nullptr, /*allow_exceptions=*/false);
    if (!doc.is_object()) return bad(name, line, "not a JSON object");
    if (!doc.contains("path") || !doc["path"].is_string() || doc["path"].get<std::string>().empty())
      return bad(name, line, "no \"path\" string");
    ManifestEntry entry;
    entry.line = line;
    for (const auto& [key, value] : doc.items()) {
      if (key == "path")
        entry.path = value.get<std::string>();
      else if (key == "music" && value.is_string() && !value.get<std::string>().empty())
        entry.music = value.get<std::string>();
      else if (key != "music")
        entry.metadata[key] = value;
    }
    out.push_back(std::move(entry));
  }
  return out;
}

}  // namespace

bool is_manifest_name(const std::string& name) {
  const std::string ext = extension_lower(name);
  return ext == "csv" || ext == "jsonl" || ext == "ndjson";
}

Result<std::vector<ManifestEntry>> read_manifest(const std::string& text, const std::string& name) {
  if (extension_lower(name) == "csv") return read_csv_manifest(text, name);
  return read_json_lines_manifest(text, name);
}

}  // namespace keypose::cli
