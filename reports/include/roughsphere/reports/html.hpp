#pragma once
// The self-contained index.html: tables first, then the figures as embedded SVG images (data:
// URIs), no script or style fetched from anywhere.
#include <string>
#include <vector>

#include "roughsphere/reports/report_data.hpp"

namespace roughsphere::reports {

struct Figure {
  std::string id, caption, svg;
};

std::string index_html(const ReportData& r, const std::vector<Figure>& figures);

}  // namespace roughsphere::reports
