#pragma once
// The built web front end as data, defined by a generated source (web/scripts/embed-cpp.mjs, or
// web_assets_placeholder.cpp when the build was configured with -DDRAGFLEET_BUILD_WEB=OFF). Use web_assets.hpp.
#include <string_view>

namespace dragfleet::web::generated {

bool built();                    //!< false for the placeholder
std::string_view page();         //!< the dashboard's index.html (refers to the hashed asset names)
std::string_view script();       //!< the bundle (IIFE): dashboard and report views, ECharts
std::string_view style();        //!< the stylesheet
std::string_view script_name();  //!< "assets/dragfleet-<hash>.js"
std::string_view style_name();   //!< "assets/dragfleet-<hash>.css"
std::string_view page_etag();    //!< quoted entity tag of the page

}  // namespace dragfleet::web::generated
