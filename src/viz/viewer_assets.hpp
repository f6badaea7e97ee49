#pragma once
// The replay page's sources (src/viz/viewer/), compiled into the library by CMake
// (cmake/LinecrewViewerAssets.cmake) so the page needs no install path at run time.

#include <string_view>

namespace linecrew::viz::detail {

/// page.html: the document with the markers <!--lc:title-->, /*lc:style*/, <!--lc:data-->,
/// /*lc:script*/.
extern const std::string_view kViewerTemplate;
/// viewer.css.
extern const std::string_view kViewerStyle;
/// The page's scripts, concatenated in load order.
extern const std::string_view kViewerScript;

}  // namespace linecrew::viz::detail
