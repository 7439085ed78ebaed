#!/usr/bin/env bash
# Fetch the JavaScript the rendered book needs at view time (MathJax 3,
# require.js, the Jupyter widget manager) from the npm registry and lay it
# out in web-assets/, so the book makes no request to another host.
# The tarballs are not committed; this script is idempotent.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
dest="$here/web-assets"
stamp="$dest/.versions"
versions="mathjax@3.2.2 requirejs@2.3.8 @jupyter-widgets/html-manager@1.0.15"
if [[ -f "$stamp" && "$(cat "$stamp")" == "$versions" ]]; then
  echo "web-assets up to date ($versions)"
  exit 0
fi
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
(cd "$work" && npm pack --silent $versions >/dev/null)
for tgz in "$work"/*.tgz; do
  name="$(basename "$tgz" .tgz)"
  mkdir -p "$work/$name" && tar xzf "$tgz" -C "$work/$name"
done
rm -rf "$dest" && mkdir -p "$dest/mathjax" "$dest/widgets"
mj="$work/mathjax-3.2.2/package/es5"
cp "$mj/tex-chtml.js" "$dest/mathjax/"
mkdir -p "$dest/mathjax/output/chtml" "$dest/mathjax/input/tex" "$dest/mathjax/ui" "$dest/mathjax/a11y"
cp -r "$mj/output/chtml/fonts" "$dest/mathjax/output/chtml/"
cp -r "$mj/input/tex/extensions" "$dest/mathjax/input/tex/"
cp -r "$mj/ui/." "$dest/mathjax/ui/"
cp -r "$mj/a11y/." "$dest/mathjax/a11y/"
cp -r "$mj/sre" "$dest/mathjax/"
cp "$work/requirejs-2.3.8/package/require.js" "$dest/widgets/"
hm="$work/jupyter-widgets-html-manager-1.0.15/package/dist"
find "$hm" -maxdepth 1 -type f ! -name '*.map' ! -name 'embed.js' ! -name '*.LICENSE.txt' -exec cp {} "$dest/widgets/" \;
# the widget manager finds its fonts relative to its AMD module id
mkdir -p "$dest/widgets/@jupyter-widgets/html-manager/dist"
find "$hm" -maxdepth 1 -type f \( -name '*.woff*' -o -name '*.ttf' -o -name '*.eot' -o -name '*.svg' \) \
  -exec cp {} "$dest/widgets/@jupyter-widgets/html-manager/dist/" \;
# require.js looks for AMD modules next to the widget manager, not on a CDN
cat > "$dest/widgets/require-config.js" <<'JS'
(function () {
  var me = document.currentScript ? document.currentScript.src : "";
  var base = me.substring(0, me.lastIndexOf("/") + 1);
  window.require.config({ baseUrl: base });
  // @jupyter-widgets typesets labels with the MathJax 2 API (MathJax.Hub.Queue);
  // the book loads MathJax 3, so give it that one call.
  function shim() {
    var mj = window.MathJax;
    if (!mj || typeof mj.typesetPromise !== "function") return false;
    if (!mj.Hub) {
      mj.Hub = { Queue: function (job) {
        var el = job && job[2];
        // chain on MathJax's own promise: two typesets must never overlap
        mj.startup.promise = mj.startup.promise
          .then(function () { return mj.typesetPromise(el ? [el] : undefined); })
          .catch(function (err) { console.error("MathJax:", err); });
      } };
    }
    return true;
  }
  if (!shim()) {
    var timer = setInterval(function () { if (shim()) clearInterval(timer); }, 20);
  }
})();
JS
echo "$versions" > "$stamp"
du -sh "$dest" | awk '{print "web-assets: " $1}'
