using System;
using System.Collections.Generic;
using System.IO;
using System.Net;
using System.Text;
using System.Text.RegularExpressions;

namespace MotionStyle.Cli.Report;

/// <summary>A figure of the report: a caption and a PNG file (embedded as a data URI).</summary>
public sealed record ReportFigure(string Caption, string PngPath);

/// <summary>
/// Writes the report page: one self-contained HTML file (no network: styles, script, figures and motion data are
/// inline), with a canvas player, the evaluation tables and the figures. Opened with <c>?selftest</c> the page tests
/// itself and writes the result as JSON into <c>#selftest</c> (for headless Chromium's <c>--dump-dom</c>).
/// </summary>
public static class ReportHtml
{
    /// <summary>The page's HTML.</summary>
    /// <param name="title">Page heading.</param>
    /// <param name="intro">A paragraph under the heading (plain text).</param>
    /// <param name="sceneJson">The player's data (<see cref="ReportScenes.ToJson"/>).</param>
    /// <param name="markdown">Tables and text in the subset of markdown <see cref="MarkdownToHtml"/> reads.</param>
    /// <param name="figures">Figures to embed.</param>
    /// <param name="credits">Attribution lines (plain text).</param>
    public static string Page(string title, string intro, string sceneJson, string markdown, IReadOnlyList<ReportFigure> figures, IReadOnlyList<string> credits)
    {
        var sb = new StringBuilder();
        sb.Append("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n");
        sb.Append("<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n");
        sb.Append("<title>").Append(E(title)).Append("</title>\n<style>\n").Append(Css).Append("</style>\n</head>\n<body>\n");
        sb.Append("<header><h1>").Append(E(title)).Append("</h1><p>").Append(E(intro)).Append("</p></header>\n");
        sb.Append("<section id=\"player-section\"><h2>Playback</h2>\n");
        sb.Append("<div class=\"controls\">");
        sb.Append("<label>Scene <select id=\"scene\"></select></label>");
        sb.Append("<button id=\"play\" type=\"button\">Play</button>");
        sb.Append("<input id=\"frame\" type=\"range\" min=\"0\" max=\"0\" value=\"0\" step=\"1\" aria-label=\"frame\">");
        sb.Append("<label>Speed <select id=\"speed\"><option value=\"0.25\">0.25×</option><option value=\"0.5\">0.5×</option><option value=\"1\" selected>1×</option><option value=\"2\">2×</option></select></label>");
        sb.Append("<label>View <select id=\"view\"><option value=\"-0.6\" selected>three-quarter</option><option value=\"0\">side</option><option value=\"-1.5708\">front</option></select></label>");
        sb.Append("<span id=\"readout\"></span></div>\n");
        sb.Append("<canvas id=\"player\" width=\"960\" height=\"440\"></canvas>\n");
        sb.Append("<p class=\"legend\"><span class=\"sw left\"></span>left side <span class=\"sw right\"></span>right side <span class=\"sw contact\"></span>foot in contact (for the translated clip: the target neutral's contacts it was corrected to). ");
        sb.Append("Each clip walks in place, turned to face the same way; time runs in seconds, so clips of different durations end at different points.</p>\n");
        sb.Append("</section>\n");
        sb.Append("<section id=\"tables\">\n").Append(MarkdownToHtml(markdown)).Append("</section>\n");
        if (figures.Count > 0)
        {
            sb.Append("<section id=\"figures\"><h2>Figures</h2>\n");
            foreach (ReportFigure f in figures)
            {
                byte[] png = File.ReadAllBytes(f.PngPath);
                sb.Append("<figure><img alt=\"").Append(E(f.Caption)).Append("\" src=\"data:image/png;base64,").Append(Convert.ToBase64String(png)).Append("\">");
                sb.Append("<figcaption>").Append(E(f.Caption)).Append("</figcaption></figure>\n");
            }
            sb.Append("</section>\n");
        }
        sb.Append("<footer>");
        foreach (string c in credits) sb.Append("<p>").Append(E(c)).Append("</p>");
        sb.Append("</footer>\n");
        sb.Append("<pre id=\"selftest\" hidden></pre>\n");
        sb.Append("<script id=\"motion-data\" type=\"application/json\">").Append(sceneJson.Replace("</", "<\\/")).Append("</script>\n");
        sb.Append("<script>\n").Append(Script).Append("</script>\n</body>\n</html>\n");
        return sb.ToString();
    }

    static string E(string s) => WebUtility.HtmlEncode(s);

    /// <summary>
    /// The markdown the evaluation renderer writes, as HTML: <c>#</c> headings (one level down), paragraphs, <c>- </c> lists,
    /// pipe tables (first row the header, second the separator), <c>**bold**</c> and <c>`code`</c>.
    /// </summary>
    public static string MarkdownToHtml(string markdown)
    {
        var sb = new StringBuilder();
        string[] lines = markdown.Replace("\r\n", "\n").Split('\n');
        int i = 0;
        var paragraph = new List<string>();
        void Flush()
        {
            if (paragraph.Count == 0) return;
            sb.Append("<p>").Append(Inline(string.Join(" ", paragraph))).Append("</p>\n");
            paragraph.Clear();
        }
        while (i < lines.Length)
        {
            string line = lines[i];
            if (line.StartsWith('#'))
            {
                Flush();
                int level = 0;
                while (level < line.Length && line[level] == '#') level++;
                int h = Math.Min(6, level + 1);
                sb.Append("<h").Append(h).Append('>').Append(Inline(line[level..].Trim())).Append("</h").Append(h).Append(">\n");
                i++;
            }
            else if (line.StartsWith('|'))
            {
                Flush();
                var rows = new List<string[]>();
                while (i < lines.Length && lines[i].StartsWith('|')) rows.Add(Cells(lines[i++]));
                sb.Append("<div class=\"table\"><table>\n");
                for (int r = 0; r < rows.Count; r++)
                {
                    if (r == 1 && Array.TrueForAll(rows[r], c => Regex.IsMatch(c, @"^:?-{3,}:?$"))) continue;
                    string tag = r == 0 ? "th" : "td";
                    sb.Append("<tr>");
                    foreach (string c in rows[r]) sb.Append('<').Append(tag).Append('>').Append(Inline(c)).Append("</").Append(tag).Append('>');
                    sb.Append("</tr>\n");
                }
                sb.Append("</table></div>\n");
            }
            else if (line.StartsWith("- "))
            {
                Flush();
                sb.Append("<ul>\n");
                while (i < lines.Length && lines[i].StartsWith("- ")) sb.Append("<li>").Append(Inline(lines[i++][2..])).Append("</li>\n");
                sb.Append("</ul>\n");
            }
            else if (line.Trim().Length == 0) { Flush(); i++; }
            else { paragraph.Add(line.Trim()); i++; }
        }
        Flush();
        return sb.ToString();
    }

    static string[] Cells(string row)
    {
        string t = row.Trim();
        if (t.StartsWith('|')) t = t[1..];
        if (t.EndsWith('|')) t = t[..^1];
        string[] cells = t.Split('|');
        for (int k = 0; k < cells.Length; k++) cells[k] = cells[k].Trim();
        return cells;
    }

    static string Inline(string s)
    {
        string e = E(s);
        e = Regex.Replace(e, @"\*\*(.+?)\*\*", "<strong>$1</strong>");
        e = Regex.Replace(e, @"`(.+?)`", "<code>$1</code>");
        return e;
    }

    const string Css = @"
body { font: 15px/1.45 system-ui, -apple-system, 'Segoe UI', 'DejaVu Sans', sans-serif; margin: 0 auto; max-width: 1100px; padding: 0 18px 40px; color: #1d2430; background: #fbfbfd; }
header h1 { margin: 20px 0 4px; font-size: 26px; }
h2 { margin-top: 30px; border-bottom: 1px solid #dde1e8; padding-bottom: 4px; }
h3 { margin-top: 22px; }
.controls { display: flex; flex-wrap: wrap; gap: 12px; align-items: center; margin: 8px 0; }
.controls input[type=range] { flex: 1 1 260px; }
button { padding: 4px 14px; font: inherit; }
canvas { width: 100%; max-width: 960px; background: #f4f6fa; border: 1px solid #d5dae3; border-radius: 6px; display: block; }
#readout { font-variant-numeric: tabular-nums; color: #4a5568; min-width: 150px; }
.legend { color: #4a5568; font-size: 13px; }
.sw { display: inline-block; width: 12px; height: 12px; border-radius: 2px; margin: 0 4px 0 10px; vertical-align: -1px; }
.sw.left { background: #2b6cb0; } .sw.right { background: #c53030; } .sw.contact { background: #2f855a; border-radius: 6px; }
.table { overflow-x: auto; }
table { border-collapse: collapse; margin: 10px 0 16px; font-size: 13px; font-variant-numeric: tabular-nums; }
th, td { border: 1px solid #d5dae3; padding: 3px 8px; text-align: right; white-space: nowrap; }
th:first-child, td:first-child { text-align: left; }
th { background: #eef1f6; }
figure { margin: 18px 0; }
figure img { max-width: 100%; border: 1px solid #e2e6ee; }
figcaption { color: #4a5568; font-size: 13px; }
footer { margin-top: 36px; color: #5a6578; font-size: 12px; border-top: 1px solid #dde1e8; }
";

    const string Script = @"
(function () {
  'use strict';
  var errors = [];
  window.addEventListener('error', function (e) { errors.push(String(e.message || e)); });
  window.addEventListener('unhandledrejection', function (e) { errors.push('unhandled rejection: ' + e.reason); });
  var data = JSON.parse(document.getElementById('motion-data').textContent);
  var canvas = document.getElementById('player');
  var ctx = canvas.getContext('2d');
  var slider = document.getElementById('frame');
  var playButton = document.getElementById('play');
  var speedSelect = document.getElementById('speed');
  var viewSelect = document.getElementById('view');
  var sceneSelect = document.getElementById('scene');
  var readout = document.getElementById('readout');
  var STEP = 30;            // slider steps per second
  var BACKGROUND = '#f4f6fa';
  var COLOURS = ['#2d3748', '#2b6cb0', '#c53030'];
  var state = { scene: 0, time: 0, playing: false, speed: 1, yaw: -0.6, last: null };

  data.scenes.forEach(function (s, i) {
    var o = document.createElement('option');
    o.value = String(i); o.textContent = s.title;
    sceneSelect.appendChild(o);
  });

  function scene() { return data.scenes[state.scene]; }
  function duration(s) {
    var d = 0;
    s.clips.forEach(function (c) { d = Math.max(d, (c.frames - 1) / c.fps); });
    return d;
  }
  function frameOf(c, t) { return Math.max(0, Math.min(c.frames - 1, Math.round(t * c.fps))); }
  function height(s) {
    if (s.height) return s.height;
    var h = 0;
    s.clips.forEach(function (c) {
      for (var i = 1; i < c.positions.length; i += 3) if (c.positions[i] > h) h = c.positions[i];
    });
    s.height = h > 0 ? h : 1; // any unit: a skeleton in metres is 1.7 high
    return h;
  }

  function setScene(i) {
    state.scene = i;
    state.time = 0;
    slider.max = String(Math.max(1, Math.round(duration(scene()) * STEP)));
    slider.value = '0';
    draw();
  }

  function draw() {
    var s = scene();
    var w = canvas.width, h = canvas.height, n = s.clips.length;
    ctx.fillStyle = BACKGROUND;
    ctx.fillRect(0, 0, w, h);
    var panel = w / n, ground = h - 46;
    // Fit the tallest skeleton: its height to the panel's height, and a stride's width (0.68 x height: 115 cm for a
    // 170 cm body) to the panel's width, in the clip's own units (cm, inches, metres alike).
    var scale = Math.min((ground - 60) / (height(s) * 1.02), panel / (0.68 * height(s)));
    var cos = Math.cos(state.yaw), sin = Math.sin(state.yaw);
    s.clips.forEach(function (c, k) {
      var f = frameOf(c, state.time), base = f * c.joints * 3, cx = panel * (k + 0.5);
      function at(j) {
        var x = c.positions[base + 3 * j], y = c.positions[base + 3 * j + 1], z = c.positions[base + 3 * j + 2];
        return [cx + (x * cos + z * sin) * scale, ground - y * scale, -x * sin + z * cos];
      }
      // floor
      ctx.strokeStyle = '#b8c0cc'; ctx.lineWidth = 1;
      ctx.beginPath(); ctx.ellipse(cx, ground, panel * 0.32, 10, 0, 0, Math.PI * 2); ctx.stroke();
      // bones, far ones first
      var bones = c.bones.map(function (b) { var p = at(b[0]), q = at(b[1]); return { p: p, q: q, side: b[2], depth: (p[2] + q[2]) / 2 }; });
      bones.sort(function (a, b) { return b.depth - a.depth; });
      ctx.lineCap = 'round';
      bones.forEach(function (b) {
        ctx.strokeStyle = COLOURS[b.side] || COLOURS[0];
        ctx.lineWidth = 4;
        ctx.beginPath(); ctx.moveTo(b.p[0], b.p[1]); ctx.lineTo(b.q[0], b.q[1]); ctx.stroke();
      });
      ctx.fillStyle = '#1a202c';
      c.visible.forEach(function (j) { var p = at(j); ctx.beginPath(); ctx.arc(p[0], p[1], 2.5, 0, Math.PI * 2); ctx.fill(); });
      // contacts
      for (var foot = 0; foot < 2; foot++) {
        if (c.contacts[foot].charAt(f) !== '1') continue;
        ctx.fillStyle = '#2f855a';
        c.feet[foot].forEach(function (j) { var p = at(j); ctx.beginPath(); ctx.arc(p[0], p[1], 5.5, 0, Math.PI * 2); ctx.fill(); });
        var toe = at(c.feet[foot][1]);
        ctx.fillRect(toe[0] - 8, ground - 2, 16, 4);
      }
      // labels
      ctx.fillStyle = '#1d2430'; ctx.textAlign = 'center';
      ctx.font = 'bold 14px sans-serif'; ctx.fillText(c.label, cx, 20);
      ctx.font = '12px sans-serif'; ctx.fillStyle = '#4a5568';
      ctx.fillText(c.name, cx, 36);
      ctx.fillText('frame ' + (f + 1) + ' / ' + c.frames + (state.time * c.fps > c.frames - 1 + 0.5 ? ' (ended)' : ''), cx, h - 14);
    });
    readout.textContent = state.time.toFixed(2) + ' s / ' + duration(s).toFixed(2) + ' s';
  }

  function tick(ts) {
    if (!state.playing) { state.last = null; return; }
    if (state.last !== null) {
      state.time += (ts - state.last) / 1000 * state.speed;
      var d = duration(scene());
      if (state.time > d) state.time = 0;
      slider.value = String(Math.round(state.time * STEP));
    }
    state.last = ts;
    draw();
    window.requestAnimationFrame(tick);
  }

  playButton.addEventListener('click', function () {
    state.playing = !state.playing;
    playButton.textContent = state.playing ? 'Pause' : 'Play';
    if (state.playing) { state.last = null; window.requestAnimationFrame(tick); }
  });
  slider.addEventListener('input', function () { state.time = Number(slider.value) / STEP; draw(); });
  speedSelect.addEventListener('change', function () { state.speed = Number(speedSelect.value); });
  viewSelect.addEventListener('change', function () { state.yaw = Number(viewSelect.value); draw(); });
  sceneSelect.addEventListener('change', function () { setScene(Number(sceneSelect.value)); });
  setScene(0);
  // #scene=N&t=SECONDS opens a scene at a time (for links and screenshots).
  (function () {
    var m = /scene=(\d+)/.exec(window.location.hash), t = /t=([0-9.]+)/.exec(window.location.hash);
    if (m && Number(m[1]) < data.scenes.length) { sceneSelect.value = m[1]; setScene(Number(m[1])); }
    if (t) { slider.value = String(Math.round(Number(t[1]) * STEP)); state.time = Number(slider.value) / STEP; draw(); }
  })();

  // Self-test, for headless browsers: ?selftest
  function inked() {
    var img = ctx.getImageData(0, 0, canvas.width, canvas.height).data, n = 0;
    for (var i = 0; i < img.length; i += 4)
      if (Math.abs(img[i] - 0xf4) + Math.abs(img[i + 1] - 0xf6) + Math.abs(img[i + 2] - 0xfa) > 60) n++;
    return n;
  }
  function changed(a, b) {
    var n = 0;
    for (var i = 0; i < a.length; i += 4) if (a[i] !== b[i] || a[i + 1] !== b[i + 1] || a[i + 2] !== b[i + 2]) n++;
    return n;
  }
  function selfTest() {
    var r = { scenes: data.scenes.length, clips: scene().clips.length };
    try {
      slider.value = '0'; slider.dispatchEvent(new Event('input'));
      r.inkFirst = inked();
      var first = ctx.getImageData(0, 0, canvas.width, canvas.height).data;
      slider.value = String(Math.round(Number(slider.max) * 0.37)); slider.dispatchEvent(new Event('input'));
      r.inkMiddle = inked();
      r.sliderTime = state.time;
      r.changedPixels = changed(first, ctx.getImageData(0, 0, canvas.width, canvas.height).data);
      var contactFrames = 0;
      scene().clips.forEach(function (c) { contactFrames += (c.contacts[0] + c.contacts[1]).split('1').length - 1; });
      r.contactFrames = contactFrames;
      if (data.scenes.length > 1) { setScene(1); r.inkSecondScene = inked(); setScene(0); }
    } catch (e) { errors.push('self-test: ' + e); }
    var before = state.time, waited = 0;
    playButton.click();
    // Headless browsers schedule animation frames irregularly (under a virtual-time budget a frame may come late):
    // poll for the first advance for up to 5 s instead of sampling once.
    window.setTimeout(function finish() {
      if (state.time === before && waited < 5000) { waited += 100; window.setTimeout(finish, 100); return; }
      // Headless Chromium under a virtual-time budget sometimes runs no animation frame at all: then drive the page's
      // own frame callback with two timestamps, so the check still covers what Play does (rafFired says which it was).
      r.rafFired = state.time !== before;
      if (!r.rafFired && state.playing) { tick(1000); tick(1100); }
      r.playAdvanced = state.time !== before;
      if (state.playing) playButton.click();
      r.errors = errors;
      r.ok = errors.length === 0 && r.inkFirst > 500 && r.inkMiddle > 500 && r.changedPixels > 100 && r.playAdvanced;
      var out = document.getElementById('selftest');
      out.textContent = JSON.stringify(r);
      out.hidden = false;
    }, 700);
  }
  if (/selftest/.test(window.location.search + window.location.hash)) window.setTimeout(selfTest, 50);
})();
";
}
