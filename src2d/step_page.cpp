/// @file step_page.cpp
/// The 2D step page (step_page.hpp).

#include "step_page.hpp"

namespace pillow {

std::string step_page(const std::string& heading, const std::vector<StepRecord>& steps) {
  auto js = [](const std::string& s) {  // a JavaScript string literal
    std::string o = "\"";
    for (char c : s) {
      if (c == '"' || c == '\\') o += '\\';
      if (c == '<') {
        o += "\\u003c";
        continue;
      }
      o += c;
    }
    return o + "\"";
  };
  std::string list;
  for (const StepRecord& s : steps)
    list += "  {file: " + js(s.file) + ", title: " + js(s.title) + ", counts: " + js(s.counts) + "},\n";
  return R"(<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>)" +
         io::xml_escape(heading) + R"(</title>
<style>
body { font-family: sans-serif; margin: 1.5em; }
#picture { border: 1px solid #ccc; max-width: 95vw; max-height: 75vh; }
button { font-size: 1.1em; margin-right: 0.5em; }
#where { font-weight: bold; margin-left: 1em; }
</style>
</head>
<body>
<h1>)" + io::xml_escape(heading) +
         R"(</h1>
<p><button id="prev">&larr; Previous</button><button id="next">Next &rarr;</button><span id="where"></span></p>
<p id="title"></p>
<p id="counts"></p>
<img id="picture" alt="step picture">
<p id="selftest"></p>
<script>
const steps = [
)" + list +
         R"(];
let at = 0;
const img = document.getElementById("picture");
function show(k) {
  at = Math.max(0, Math.min(steps.length - 1, k));
  img.src = steps[at].file;
  document.getElementById("where").textContent = "step " + (at + 1) + " of " + steps.length;
  document.getElementById("title").textContent = steps[at].title;
  document.getElementById("counts").textContent = steps[at].counts;
  document.getElementById("prev").disabled = at === 0;
  document.getElementById("next").disabled = at === steps.length - 1;
}
document.getElementById("prev").addEventListener("click", () => show(at - 1));
document.getElementById("next").addEventListener("click", () => show(at + 1));
document.addEventListener("keydown", (e) => {
  if (e.key === "ArrowRight") show(at + 1);
  if (e.key === "ArrowLeft") show(at - 1);
});
show(0);
if (location.search.indexOf("selftest") >= 0) {
  const seen = [];
  const out = document.getElementById("selftest");
  function loaded() {
    if (img.naturalWidth === 0) { out.textContent = "selftest failed: step " + (at + 1) + " did not load"; return; }
    seen.push(at);
    if (at < steps.length - 1) { document.getElementById("next").click(); return; }
    img.removeEventListener("load", loaded);
    document.getElementById("prev").click();
    const back = at === steps.length - 2;
    document.dispatchEvent(new KeyboardEvent("keydown", {key: "ArrowRight"}));
    const right = at === steps.length - 1;
    document.dispatchEvent(new KeyboardEvent("keydown", {key: "ArrowLeft"}));
    const left = at === steps.length - 2;
    out.textContent = back && right && left && seen.length === steps.length
      ? "selftest passed: " + steps.length + " steps loaded through the Next button; Previous and the arrow keys moved back and forth"
      : "selftest failed: " + seen.length + " of " + steps.length + " steps, Previous " + back + ", arrow keys " + right + " " + left;
  }
  img.addEventListener("load", loaded);
  img.addEventListener("error", () => { out.textContent = "selftest failed: step " + (at + 1) + " did not load"; });
  if (img.complete && img.naturalWidth > 0) loaded();
}
</script>
</body>
</html>
)";
}

}  // namespace pillow
