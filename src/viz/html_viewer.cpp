// The replay page: the embedded template with the page's styles, script and data put in.
#include "linecrew/viz/html_viewer.hpp"

#include <string_view>
#include <utility>
#include <vector>

#include "svg_util.hpp"
#include "viewer_assets.hpp"

namespace linecrew::viz {
namespace {

/// The template with each marker replaced once, in one pass over the template, so text put in
/// (a title, the data) is never searched for markers itself.
std::string fill_template(std::string_view page,
                          const std::vector<std::pair<std::string_view, std::string_view>>& parts) {
  std::string out;
  std::size_t from = 0;
  for (;;) {
    std::size_t best = std::string_view::npos;
    const std::pair<std::string_view, std::string_view>* which = nullptr;
    for (const auto& part : parts) {
      const std::size_t at = page.find(part.first, from);
      if (at < best) {
        best = at;
        which = &part;
      }
    }
    if (!which) break;
    out.append(page.substr(from, best - from));
    out.append(which->second);
    from = best + which->first.size();
  }
  out.append(page.substr(from));
  return out;
}

}  // namespace

std::string script_safe_json(const nlohmann::json& data) {
  const std::string text = data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string out;
  out.reserve(text.size() + text.size() / 64);
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    // Outside strings JSON has none of these bytes, so each escape lands inside a string.
    if (c == '<') {
      out += "\\u003c";
    } else if (c == '>') {
      out += "\\u003e";
    } else if (c == '&') {
      out += "\\u0026";
    } else if (c == '\xE2' && i + 2 < text.size() && text[i + 1] == '\x80' &&
               (text[i + 2] == '\xA8' || text[i + 2] == '\xA9')) {
      out += text[i + 2] == '\xA8' ? "\\u2028" : "\\u2029";  // line separators break old JS
      i += 2;
    } else {
      out += c;
    }
  }
  return out;
}

std::string render_viewer_html(const nlohmann::json& viewer_data) {
  const auto title = viewer_data.find("title");
  const std::string name =
      title != viewer_data.end() && title->is_string() ? title->get<std::string>() : "mission";
  const std::string escaped_title = detail::escape(name);
  const std::string data = script_safe_json(viewer_data);
  return fill_template(detail::kViewerTemplate, {{"<!--lc:title-->", escaped_title},
                                                 {"/*lc:style*/", detail::kViewerStyle},
                                                 {"<!--lc:data-->", data},
                                                 {"/*lc:script*/", detail::kViewerScript}});
}

std::string render_viewer_html(const model::Scenario& scenario, const TraceData& trace,
                               const ViewerOptions& options) {
  return render_viewer_html(viewer_data(scenario, trace, options));
}

std::string render_viewer_html(const model::Problem& problem, const model::Plan& plan,
                               const ViewerOptions& options, const battery::BatteryModel& battery) {
  return render_viewer_html(viewer_data(problem, plan, options, battery));
}

}  // namespace linecrew::viz
