// Test helper: writes the HTML page for an existing GLB (sgv export writes pages from groups; the browser
// tests also need pages for hand-made GLBs). Usage: sgv_html_page IN.glb OUT.html [TITLE]
#include <cstdio>
#include <exception>
#include <fstream>
#include <iterator>
#include <vector>

#include "common/output_file.hpp"
#include "html/html.hpp"

int main(int argc, char** argv) {
  if (argc < 3 || argc > 4) {
    std::fprintf(stderr, "usage: sgv_html_page IN.glb OUT.html [TITLE]\n");
    return 2;
  }
  try {
    std::ifstream in(argv[1], std::ios::binary);
    if (!in) throw std::runtime_error(std::string("cannot read ") + argv[1]);
    std::vector<std::uint8_t> glb((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    sgv::exporters::HtmlOptions options;
    if (argc == 4) options.title = argv[3];
    sgv::exporters::write_file_atomically(argv[2], sgv::exporters::to_html(glb, options));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sgv_html_page: %s\n", e.what());
    return 1;
  }
  return 0;
}
