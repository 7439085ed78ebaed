// Rules of the browser check that read a rendered page (run inside the page by check.mjs).
//
// Each function here is passed to page.evaluate(), so it must be self-contained: no imports, no
// closures over module variables; everything it needs comes in its one argument.
//
// Rules (the id is printed with every violation):
//   raw-markdown   markdown table syntax (`| a | b |`, `|---|`) in prose or in an output
//   raw-math       `$...$`, `$$` or TeX commands (\frac, \begin{...}) left as text, outside code
//   overflow       an element wider than the content column (or cut off by a clipping box) that is not
//                  inside its own scroll box (overflow-x: auto/scroll); the page scrolling sideways
//   traceback      `Traceback`, IPython's `---->` arrows or frame lines (`Cell In[3], line 5`,
//                  `File "...", line 3`) anywhere in the page text
//   path           an absolute file-system path (the build folder, /tmp, /root, /home, /Users,
//                  site-packages, file://) anywhere in the page text
//   objectives     a chapter page (under notebooks/) without a "Learning objectives" admonition before
//                  its first section
//   summary        a chapter page without a "Summary" section
//   budget         more than 3 MB (3,000,000 bytes) of precomputed frames (the data: images of the page's
//                  stiffkit.player players, as the page carries them) on one page
//                  (issue 12 item 4)
// The slider rule (a slider whose movement changes no figure) needs keyboard input: see check.mjs.

export function inspectPage({ isChapter, forbidden, frameBudget = 3_000_000 }) {
  const out = [];
  const clip = (s, n = 140) => {
    s = s.replace(/\s+/g, " ").trim();
    return s.length > n ? s.slice(0, n) + "…" : s;
  };
  const add = (rule, text) => out.push({ rule, text });
  const column = document.querySelector("article.bd-article") ?? document.querySelector("main") ?? document.body;

  // ---------------------------------------------------------------- text, grouped by block element
  const SKIP = "script, style, noscript, template, mjx-container, mjx-assistive-mml, .MathJax";
  const displayOf = new Map();
  const isInline = (el) => {
    if (!displayOf.has(el)) displayOf.set(el, getComputedStyle(el).display);
    return displayOf.get(el).startsWith("inline") || displayOf.get(el) === "contents";
  };
  const blocks = new Map(); // block element -> { text, prose }
  const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_ELEMENT | NodeFilter.SHOW_TEXT, {
    acceptNode: (n) => (n.nodeType === 1 && n.matches(SKIP) ? NodeFilter.FILTER_REJECT : NodeFilter.FILTER_ACCEPT),
  });
  for (let n = walker.nextNode(); n; n = walker.nextNode()) {
    if (n.nodeType !== 3) continue;
    let b = n.parentElement;
    while (b && b !== document.body && isInline(b)) b = b.parentElement;
    if (!b) continue;
    const p = n.parentElement;
    // prose or output: inside the column, not a code cell's source, not a code block or literal of the prose
    const inOutput = p.closest(".cell_output, .output") !== null;
    // (an API signature, dt.sig, is code too)
    const prose = column.contains(p) && !p.closest(".cell_input, .sig") &&
      (inOutput || !p.closest("pre, code, .highlight"));
    const entry = blocks.get(b) ?? { text: "", prose: false };
    entry.text += n.nodeValue;
    // a block counts as prose only through its prose text; keep code text out of the prose rules
    if (prose) { entry.prose = true; entry.proseText = (entry.proseText ?? "") + n.nodeValue; }
    blocks.set(b, entry);
  }
  const where = (el) => (el.closest(".cell_output, .output") ? "output" : "prose");

  const tableRow = /^\s*\|(?:[^|\n]*\|){2,}\s*$/m;
  const tableSep = /\|\s*:?-{3,}:?\s*\||^\s*:?-{3,}:?\s*\|\s*:?-{3,}/m;
  const dollar = /(^|[^\\$\w])\$(?!\s)[^$\n]{1,300}?[^\s\\]\$(?!\w)|\$\$|(^|[^\\$\w])\$[^\s$]\$(?!\w)/;
  const tex = /\\(?:begin|end)\{[a-z]+\*?\}|\\(?:left|right)[()[\]|.]|\\(?:frac|dfrac|mathbf|mathrm|mathit|boldsymbol|sqrt|cdot|times|partial|alpha|beta|gamma|Delta|Sigma|chi|tau|theta|lambda)(?![a-zA-Z])/;
  const traceback = [
    [/\bTraceback\b/, "Traceback"],
    [/-{2,}>\s*\d+/, "IPython arrow"],
    [/\bCell In\s*\[\d*\],?\s*line \d+/, "IPython frame"],
    [/<ipython-input-\d+/, "IPython frame"],
    [/^\s*File "[^"\n]+", line \d+/m, "Python frame"],
    [/\bFile [~\/][^\n]*:\d+, in \S+/, "IPython frame"],
  ];
  const esc = (s) => s.replace(/[.*+?^${}()|[\]\\]/g, "\\$&");
  const pathRe = new RegExp(
    "(?:^|[\\s\"'`(\\[=:,;])((?:" +
      [...forbidden.map(esc), "/tmp/", "/root(?=[/\\s\"'),;:]|$)", "/home/", "/Users/", "/var/folders/", "/private/var/"]
        .join("|") +
      ")[^\\s\"'`<>)\\]]*)|(file:///?[^\\s\"'`<>)]+)|([^\\s\"'`<>(]*site-packages/[^\\s\"'`<>)]*)",
    "m");

  for (const [el, { text, prose, proseText }] of blocks) {
    if (!text.trim()) continue;
    if (prose) {
      const t = proseText;
      if (tableRow.test(t) || tableSep.test(t)) {
        const lines = t.split("\n");
        const hit = lines.find((l) => tableRow.test(l)) ?? lines.find((l) => tableSep.test(l)) ?? t;
        add("raw-markdown", `${where(el)}: "${clip(hit)}"`);
      }
      const m = t.match(dollar) ?? t.match(tex);
      if (m) {
        const i = Math.max(0, m.index - 40);
        add("raw-math", `${where(el)}: "${clip(t.slice(i, m.index + m[0].length + 40))}"`);
      }
    }
    // a doctest's "Traceback (most recent call last):" followed by "..." shows no frame: the idiom is allowed
    const shown = text.replace(/Traceback \(most recent call last\):\s*\.\.\.(?=\s)/g, "");
    for (const [re, what] of traceback) {
      const m = shown.match(re);
      if (m) {
        const i = Math.max(0, m.index - 30);
        add("traceback", `${what}: "${clip(shown.slice(i, m.index + m[0].length + 60))}"`);
        break;
      }
    }
    const m = text.match(pathRe);
    if (m) {
      const found = (m[1] ?? m[2] ?? m[3]).replace(/[.,;:]+$/, "");
      add("path", `"${clip(found, 100)}" in "${clip(text.slice(Math.max(0, m.index - 40), m.index + m[0].length + 40))}"`);
    }
  }
  for (const a of document.querySelectorAll('a[href^="file:"], img[src^="file:"]')) {
    add("path", `link to ${clip(a.getAttribute("href") ?? a.getAttribute("src"), 100)}`);
  }

  // ---------------------------------------------------------------- geometry
  const describe = (el) => {
    const cls = [...el.classList].slice(0, 3).join(".");
    return `<${el.tagName.toLowerCase()}${cls ? "." + cls : ""}>`;
  };
  const doc = document.documentElement;
  if (doc.scrollWidth > window.innerWidth + 1) {
    add("overflow", `the page scrolls sideways: ${doc.scrollWidth} px wide in a ${window.innerWidth} px window`);
  }
  const col = column.getBoundingClientRect();
  const colRight = column === document.body ? window.innerWidth : col.left + column.clientLeft + column.clientWidth;
  const overflowOf = new Map();
  const ov = (el) => {
    if (!overflowOf.has(el)) overflowOf.set(el, getComputedStyle(el).overflowX);
    return overflowOf.get(el);
  };
  const reported = [];
  const all = column.querySelectorAll("*");
  for (const el of all) {
    if (el.closest("mjx-container") && el.tagName.toLowerCase() !== "mjx-container") continue;
    if (reported.some((r) => r.contains(el))) continue;
    const r = el.getBoundingClientRect();
    if (r.width === 0 || r.height === 0) continue;
    const style = getComputedStyle(el);
    if (style.position === "fixed" || style.visibility !== "visible" || style.opacity === "0") continue;
    let problem = null;
    // the element's own content: cut off by its own clipping (a truncated label), or spilling out of it
    let right = r.right;
    const o = style.overflowX;
    if (el.clientWidth > 0 && el.scrollWidth > el.clientWidth + 1 && !el.matches("span.math, mjx-container")) {
      if (o === "hidden" || o === "clip") {
        problem = `cut off: its content is ${el.scrollWidth} px wide in a ${el.clientWidth} px box (overflow-x ${o})`;
      } else if (o === "visible") {
        right = Math.max(right, r.left + el.clientLeft + el.scrollWidth);
      }
    }
    // walk up to the column: a scroll box is fine, a clipping box or the column's edge is not
    for (let a = el.parentElement; a && !problem; a = a.parentElement) {
      if (a === column) {
        if (right > colRight + 1) {
          problem = `${Math.round(right - r.left)} px wide, ${Math.round(right - colRight)} px past the column's edge ` +
            `(column ${Math.round(colRight - col.left)} px)`;
        }
        break;
      }
      const oa = ov(a);
      if (oa === "auto" || oa === "scroll") break; // its own scroll box
      if (oa === "hidden" || oa === "clip") {
        const ar = a.getBoundingClientRect();
        const edge = ar.left + a.clientLeft + a.clientWidth;
        if (right > edge + 1) {
          problem = `cut off: ${Math.round(right - edge)} px past the edge of ${describe(a)} (overflow-x ${oa})`;
          break;
        }
      }
    }
    if (problem) {
      reported.push(el);
      add("overflow", `${describe(el)} ${problem}: "${clip(el.textContent || el.getAttribute("alt") || "", 90)}"`);
    }
  }

  // ---------------------------------------------------------------- frame budget
  let frameBytes = 0, players = 0;
  for (const p of document.querySelectorAll(".stiffkit-player")) {
    players += 1;
    for (const m of p.innerHTML.matchAll(/data:image\/[a-z0-9.+-]+;base64,[A-Za-z0-9+/=]*/g)) frameBytes += m[0].length;
  }
  if (frameBytes > frameBudget) {
    add("budget", `${players} player(s) carry ${(frameBytes / 1e6).toFixed(2)} MB of frames, ` +
      `more than the ${(frameBudget / 1e6).toFixed(2)} MB a page may`);
  }

  // ---------------------------------------------------------------- chapter skeleton
  if (isChapter) {
    const heading = (h) => {
      const c = h.cloneNode(true);
      c.querySelectorAll(".headerlink").forEach((x) => x.remove());
      return c.textContent.replace(/\s+/g, " ").trim();
    };
    const h2s = [...column.querySelectorAll("section > h2")];
    const firstSection = h2s[0];
    const objectives = [...column.querySelectorAll(".admonition")].find((a) =>
      /learning objectives/i.test(a.querySelector(".admonition-title")?.textContent ?? ""));
    if (!objectives) {
      add("objectives", "no \"Learning objectives\" admonition");
    } else if (firstSection && (firstSection.compareDocumentPosition(objectives) & Node.DOCUMENT_POSITION_FOLLOWING)) {
      add("objectives", `the "Learning objectives" admonition comes after the first section "${heading(firstSection)}"`);
    }
    const sections = h2s.map(heading);
    if (!sections.some((t) => /^(\d+(\.\d+)*\.?\s+)?Summary$/i.test(t))) {
      add("summary", `no "Summary" section (sections: ${clip(sections.join(" | "), 200) || "none"})`);
    }
  }
  return out;
}

// The figures of a slider's panel: what must change when the slider moves.
export function panelFigures(el) {
  const panel = el.closest(".stiffkit-player, .cell_output, .widget-interact, .output") ?? el.parentElement;
  const sig = [];
  for (const f of panel.querySelectorAll("img, canvas, svg")) {
    if (f.closest(".widget-slider, .widget-hslider, .skp-row")) continue; // the slider's own drawing
    if (f.tagName === "IMG") sig.push(f.currentSrc || f.src);
    else if (f.tagName === "CANVAS") { try { sig.push(f.toDataURL()); } catch { sig.push("canvas"); } }
    else sig.push(f.outerHTML);
  }
  return sig;
}
