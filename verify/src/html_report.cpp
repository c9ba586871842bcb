#include "exactgrasp/verify/html_report.hpp"

#include <ostream>
#include <sstream>
#include <string>

#include "exactgrasp/exact/oracle.hpp"
#include "exactgrasp/verify/certificate_io.hpp"
#include "exactgrasp/verify/draw.hpp"

namespace exactgrasp {
namespace {

// JSON inside <script type="application/json">: only "</script" could end it early; '<' occurs
// only inside JSON strings, where \u003c means the same character.
std::string script_safe(const std::string& json) {
  std::string o;
  o.reserve(json.size());
  for (char c : json) {
    if (c == '<') o += "\\u003c";
    else o += c;
  }
  return o;
}

const char* const kStyle = R"CSS(
body { font-family: sans-serif; font-size: 14px; margin: 1.2em; color: #222; }
h1 { font-size: 1.4em; margin: 0 0 .3em; }
h2 { font-size: 1.15em; margin: 1.2em 0 .4em; }
.source { color: #555; margin-bottom: .6em; }
.counts .count { display: inline-block; margin: 0 1.2em .3em 0; }
.verdict { font-weight: bold; margin: .4em 0; }
.verdict.ok { color: #1a7a2a; } .verdict.bad { color: #b00000; }
table { border-collapse: collapse; }
th, td { border: 1px solid #ddd; padding: 4px 8px; vertical-align: top; text-align: left; }
th { background: #f2f2f2; }
#eg-diffs th[data-sort] { cursor: pointer; user-select: none; }
#eg-diffs th[data-dir="asc"]::after { content: " \25B2"; }
#eg-diffs th[data-dir="desc"]::after { content: " \25BC"; }
.controls { margin: .5em 0; }
.controls label { margin-right: 1em; }
.kind-missing { color: #8a4b00; } .kind-extra { color: #b00000; }
.reason-key { font-family: monospace; font-weight: bold; }
.words { font-weight: bold; margin-bottom: .3em; max-width: 46em; }
.details { margin: .2em 0; padding-left: 1.2em; max-width: 46em; }
.cert { margin-top: .4em; max-width: 46em; }
.cert code, .raw { font-size: 12px; word-break: break-all; }
td.why { min-width: 14em; overflow-wrap: anywhere; }
.pic svg { width: clamp(240px, 30vw, 420px); height: auto; border: 1px solid #eee; cursor: zoom-in; }
.pic.big svg { width: 800px; cursor: zoom-out; }
.margin, .grasp { font-family: monospace; white-space: nowrap; }
.pic .note { display: block; max-width: 18em; }
.note { color: #666; }
tr.diff[hidden] { display: none; }
#eg-qtable th[data-qsort] { cursor: pointer; user-select: none; }
#eg-qtable th[data-dir="asc"]::after { content: " \25B2"; }
#eg-qtable th[data-dir="desc"]::after { content: " \25BC"; }
#eg-qtable td.num { font-family: monospace; white-space: nowrap; }
tr.qrow.off td { background: #fde8e8; }
tr.qrow.off td.qoff { color: #b00000; font-weight: bold; }
tr.qrow td.qoff { color: #1a7a2a; }
)CSS";

// Renders the embedded report. Generic: every top-level number is a count, every summary group an
// array of {reason, count, text} (or a number), every field of a difference is shown (unknown
// ones as "name: value"). State in the URL fragment: kind, reason, q, sort, dir.
const char* const kScript = R"JS(
(function () {
  'use strict';
  var data = JSON.parse(document.getElementById('eg-report').textContent);
  var pageInfo = document.getElementById('eg-report').dataset;
  var extras = JSON.parse(document.getElementById('eg-extras').textContent);
  var MAX_ROWS = 10000;
  function $(id) { return document.getElementById(id); }
  function el(tag, attrs) {
    var e = document.createElement(tag);
    for (var k in attrs || {}) if (attrs[k] !== undefined && attrs[k] !== null) e.setAttribute(k, attrs[k]);
    for (var i = 2; i < arguments.length; ++i) {
      var c = arguments[i];
      if (c === null || c === undefined) continue;
      e.append(typeof c === 'string' || typeof c === 'number' ? String(c) : c);
    }
    return e;
  }
  function words(key) { return String(key).replace(/_/g, ' '); }
  function show(v) { return typeof v === 'string' ? v : JSON.stringify(v); }

  // ---- counts and verdict ----
  $('eg-source').textContent = (data.contacts || '') + (data.grasps ? '  against  ' + data.grasps : '') +
      (data.arity ? '  (' + (data.arity === 2 ? 'pairs' : 'triples') + ')' : '');
  var counts = $('eg-counts');
  Object.keys(data).forEach(function (k) {
    if (typeof data[k] === 'number' && k !== 'arity')
      counts.append(el('span', {'class': 'count', 'data-key': k, 'data-value': data[k]}, el('b', {}, data[k]), ' ' + words(k)));
  });
  var diffs = Array.isArray(data.differences) ? data.differences : [];
  var verdict = $('eg-verdict');
  verdict.textContent = diffs.length === 0 ? 'no differences: the list agrees with the exact truth'
      : diffs.length + ' difference' + (diffs.length === 1 ? '' : 's') + ' from the exact truth';
  verdict.className = 'verdict ' + (diffs.length === 0 ? 'ok' : 'bad');

  // ---- summary by reason ----
  var sbody = $('eg-summary-body');
  function summaryRow(group, reason, count, text) {
    var link = reason ? el('a', {href: '#' + new URLSearchParams({kind: group, reason: reason}).toString()}, reason) : '';
    sbody.append(el('tr', {'class': 'summary-row', 'data-group': group, 'data-reason': reason, 'data-count': count},
        el('td', {}, group), el('td', {'class': 'reason-key'}, link), el('td', {}, count), el('td', {}, text || '')));
  }
  var summary = data.summary || {};
  Object.keys(summary).forEach(function (group) {
    var v = summary[group];
    if (Array.isArray(v)) v.forEach(function (e) { summaryRow(group, String(e.reason), e.count, e.text); });
    else if (typeof v === 'number') { if (v) summaryRow(group, '', v, group === 'unexplained' ? 'beyond --max-explained ' + data.max_explained : ''); }
    else if (v && typeof v === 'object')
      Object.keys(v).forEach(function (r) {
        var e = v[r];
        summaryRow(group, r, typeof e === 'object' ? e.count : e, typeof e === 'object' ? e.text : '');
      });
  });
  if (!sbody.children.length) $('eg-summary').append(el('p', {'class': 'note'}, 'nothing to summarise'));

  // ---- the differences ----
  var known = {kind: 1, grasp: 1, line: 1, explained: 1, fc: 1, reason: 1, text: 1, margin: 1, margin_decimal: 1,
               details: 1, conditions: 1, direction: 1, normal: 1};
  var tbody = $('eg-diff-body');
  var rows = [];
  // Each difference's picture and certificate, found by its grasp as the JSON report prints it:
  // counted from index_base (the page's data-base), or from 0 if the report's grasps match that
  // way more often.
  var base = Number(pageInfo.base || 0);
  function keyed(shift) {
    var m = {};
    extras.forEach(function (x) { m[x.grasp.map(function (c) { return c + shift; }).join(' ')] = x; });
    return m;
  }
  function hits(m) {
    return diffs.filter(function (d) { return Array.isArray(d.grasp) && m[d.grasp.join(' ')]; }).length;
  }
  var extraOf = keyed(base);
  if (base) { var zero = keyed(0); if (hits(zero) > hits(extraOf)) extraOf = zero; }
  function certificateCell(c) {
    if (!c) return null;
    var sentence;
    if (c.fc === true && Array.isArray(c.lambda))
      sentence = 'force closure: \u03a3 \u03bb\u2096 w\u2096 = 0 with every \u03bb\u2096 > 0, \u03bb = (' + c.lambda.join(', ') + ')';
    else if (c.fc === false && Array.isArray(c.normal))
      sentence = 'not force closure: the plane v = (' + c.normal.join(', ') + ') has v\u00b7w \u2265 0 for every boundary wrench w';
    else sentence = 'certificate';
    return el('div', {'class': 'cert'}, el('div', {}, sentence), el('code', {}, JSON.stringify(c)));
  }
  diffs.slice(0, MAX_ROWS).forEach(function (d, i) {
    var x = Array.isArray(d.grasp) ? extraOf[d.grasp.join(' ')] || null : null;
    var reason = d.reason !== undefined ? String(d.reason) : (d.explained === false ? '(not explained)' : '');
    var grasp = Array.isArray(d.grasp) ? d.grasp.join(' ') : show(d.grasp);
    var search = [d.kind, grasp, reason, d.text || ''].concat(d.details || []).join(' ').toLowerCase();
    var tr = el('tr', {'class': 'diff', id: 'eg-d' + i, 'data-index': i, 'data-kind': d.kind || '', 'data-reason': reason,
                       'data-grasp': grasp, 'data-margin': d.margin !== undefined ? d.margin : '',
                       'data-line': d.line !== undefined ? d.line : ''});
    tr.searchText = search;
    tr.append(el('td', {}, i + 1));
    tr.append(el('td', {'class': 'kind-' + d.kind}, d.kind || ''));
    tr.append(el('td', {'class': 'grasp'}, grasp));
    tr.append(el('td', {'class': 'reason-key'}, reason));
    tr.append(el('td', {'class': 'margin', title: d.margin !== undefined ? 'exact: ' + d.margin : ''},
                 d.margin_decimal !== undefined ? d.margin_decimal : (d.margin !== undefined ? d.margin : '')));
    tr.append(el('td', {}, d.line !== undefined ? d.line : ''));
    var pic = el('td', {'class': 'pic'});
    if (x && x.picture && $(x.picture)) {
      var node = $(x.picture);
      node.hidden = false;
      pic.append(node);
      pic.addEventListener('click', function () { pic.classList.toggle('big'); });
    } else if (x && Array.isArray(d.grasp)) {
      pic.append(el('span', {'class': 'note'}, 'no picture here (the page draws the first ' + pageInfo.pictures +
                    '): exactgrasp draw CONTACTS --grasp ' + d.grasp.join(',')));
    }
    tr.append(pic);
    var why = el('td', {'class': 'why'});
    if (d.text) why.append(el('div', {'class': 'words'}, d.text));
    if (Array.isArray(d.details) && d.details.length) {
      var ul = el('ul', {'class': 'details'});
      d.details.forEach(function (t) { ul.append(el('li', {}, t)); });
      why.append(ul);
    }
    if (Array.isArray(d.conditions) && d.conditions.length) {
      var cd = el('details', {}, el('summary', {}, 'case conditions of the thesis algorithm (' + d.conditions.length + ')'));
      var cl = el('ul', {'class': 'details'});
      d.conditions.forEach(function (t) { cl.append(el('li', {}, t)); });
      cd.append(cl);
      why.append(cd);
    }
    var other = Object.keys(d).filter(function (k) { return !known[k]; });
    if (other.length) {
      var dl = el('ul', {'class': 'details more'});
      other.forEach(function (k) { dl.append(el('li', {}, words(k) + ': ' + show(d[k]))); });
      why.append(dl);
    }
    if (d.explained === false) why.append(el('div', {'class': 'note'}, 'not explained (beyond --max-explained)'));
    if (x) why.append(certificateCell(x.certificate));
    tr.append(why);
    tbody.append(tr);
    rows.push(tr);
  });
  if (diffs.length > MAX_ROWS)
    $('eg-table-note').textContent = 'the first ' + MAX_ROWS + ' of ' + diffs.length + ' differences are shown; all are in the JSON report';

  // ---- filter and sort, with the state in the URL fragment ----
  function distinct(attr) {
    var seen = {};
    rows.forEach(function (r) { seen[r.getAttribute(attr)] = 1; });
    return Object.keys(seen).sort();
  }
  function fill(select, values) {
    select.append(el('option', {value: ''}, 'all'));
    values.forEach(function (v) { select.append(el('option', {value: v}, v)); });
  }
  fill($('eg-kind'), distinct('data-kind'));
  fill($('eg-reason'), distinct('data-reason'));
  function rational(s) {
    var m = /^(-?\d+)(?:\/(\d+))?$/.exec(String(s));
    if (!m || typeof BigInt !== 'function') return null;
    return [BigInt(m[1]), BigInt(m[2] || '1')];
  }
  function cmpMargin(a, b) {
    var x = rational(a.getAttribute('data-margin')), y = rational(b.getAttribute('data-margin'));
    if (!x || !y) return (x ? -1 : 0) + (y ? 1 : 0);
    var l = x[0] * y[1], r = y[0] * x[1];
    return l < r ? -1 : l > r ? 1 : 0;
  }
  function cmpGrasp(a, b) {
    var x = a.getAttribute('data-grasp').split(' ').map(Number), y = b.getAttribute('data-grasp').split(' ').map(Number);
    for (var k = 0; k < Math.min(x.length, y.length); ++k) if (x[k] !== y[k]) return x[k] - y[k];
    return x.length - y.length;
  }
  function cmpNumber(attr) {
    return function (a, b) {
      var x = a.getAttribute(attr), y = b.getAttribute(attr);
      var p = x === '' ? Infinity : Number(x), q = y === '' ? Infinity : Number(y);
      return p < q ? -1 : p > q ? 1 : 0;
    };
  }
  function cmpRational(attr) {
    return function (a, b) {
      var x = rational(a.getAttribute(attr)), y = rational(b.getAttribute(attr));
      if (!x || !y) return (x ? -1 : 0) + (y ? 1 : 0);
      var l = x[0] * y[1], r = y[0] * x[1];
      return l < r ? -1 : l > r ? 1 : 0;
    };
  }
  function cmpText(attr) { return function (a, b) { return a.getAttribute(attr).localeCompare(b.getAttribute(attr)); }; }
  // ---- the quality check (verify --quality-column): reported against exact, one row a listed grasp ----
  var quality = data.quality && typeof data.quality === 'object' ? data.quality : null;
  var qrows = [];
  var qsorts = {index: cmpNumber('data-index'), grasp: cmpGrasp, line: cmpNumber('data-line'),
                reported: cmpRational('data-reported'), exact: cmpNumber('data-rank'), off: cmpText('data-off')};
  if (quality) {
    $('eg-quality').hidden = false;
    $('eg-quality-head').textContent = 'metric ' + quality.metric + ', column ' + quality.column + ': ' + quality.listed +
        ' listed, ' + quality.off + ' off by more than ' + quality.tolerance + ' (--tolerate-quality); ' +
        quality.inversions + ' inversions of ' + quality.pairs + ' pairs (Kendall distance ' + quality.kendall_distance +
        '; exact ties ' + quality.exact_ties + ', reported ties ' + quality.reported_ties + '); parameters ' + quality.parameters;
    var qbody = $('eg-qbody');
    (Array.isArray(quality.grasps) ? quality.grasps : []).slice(0, MAX_ROWS).forEach(function (q, i) {
      var grasp = Array.isArray(q.grasp) ? q.grasp.join(' ') : show(q.grasp);
      var tr = el('tr', {'class': 'qrow' + (q.off ? ' off' : ''), 'data-index': i, 'data-grasp': grasp,
                         'data-line': q.line, 'data-reported': q.reported, 'data-exact': q.exact, 'data-rank': q.rank,
                         'data-off': q.off ? 'yes' : 'no'});
      tr.append(el('td', {}, i + 1), el('td', {'class': 'grasp'}, grasp), el('td', {}, q.line),
                el('td', {'class': 'num'}, q.reported),
                el('td', {'class': 'num', title: q.eps2 !== null && q.eps2 !== undefined ? 'eps^2 = ' + q.eps2 : 'certified enclosure'},
                   q.exact),
                el('td', {'class': 'num'}, q.eps_decimal),
                el('td', {'class': 'qoff'}, q.off ? 'off' : 'within'));
      qbody.append(tr);
      qrows.push(tr);
    });
  }
  var sorts = {index: cmpNumber('data-index'), kind: cmpText('data-kind'), grasp: cmpGrasp, reason: cmpText('data-reason'),
               margin: cmpMargin, line: cmpNumber('data-line')};
  function readState() {
    var s = location.hash.length > 1 ? location.hash.slice(1) : location.search.slice(1);
    var p = new URLSearchParams(s);
    return {kind: p.get('kind') || '', reason: p.get('reason') || '', q: p.get('q') || '',
            sort: sorts[p.get('sort')] ? p.get('sort') : 'index', dir: p.get('dir') === 'desc' ? 'desc' : 'asc',
            qsort: qsorts[p.get('qsort')] ? p.get('qsort') : 'index', qdir: p.get('qdir') === 'desc' ? 'desc' : 'asc'};
  }
  var state = readState();
  function writeState() {
    var p = new URLSearchParams();
    ['kind', 'reason', 'q'].forEach(function (k) { if (state[k]) p.set(k, state[k]); });
    if (state.sort !== 'index' || state.dir !== 'asc') { p.set('sort', state.sort); p.set('dir', state.dir); }
    if (state.qsort !== 'index' || state.qdir !== 'asc') { p.set('qsort', state.qsort); p.set('qdir', state.qdir); }
    var h = p.toString();
    if (h !== location.hash.slice(1)) history.replaceState(null, '', h ? '#' + h : location.pathname + location.search);
  }
  function apply() {
    $('eg-kind').value = state.kind;
    $('eg-reason').value = state.reason;
    $('eg-q').value = state.q;
    var q = state.q.toLowerCase(), shown = 0;
    rows.forEach(function (r) {
      var ok = (!state.kind || r.getAttribute('data-kind') === state.kind) &&
               (!state.reason || r.getAttribute('data-reason') === state.reason) &&
               (!q || r.searchText.indexOf(q) >= 0);
      r.hidden = !ok;
      if (ok) ++shown;
    });
    var cmp = sorts[state.sort], sign = state.dir === 'desc' ? -1 : 1;
    var order = rows.slice().sort(function (a, b) {
      return sign * cmp(a, b) || (Number(a.getAttribute('data-index')) - Number(b.getAttribute('data-index')));
    });
    order.forEach(function (r) { tbody.append(r); });
    document.querySelectorAll('#eg-diffs th[data-sort]').forEach(function (th) {
      if (th.getAttribute('data-sort') === state.sort) th.setAttribute('data-dir', state.dir);
      else th.removeAttribute('data-dir');
    });
    var status = $('eg-shown');
    status.textContent = 'showing ' + shown + ' of ' + rows.length + ' differences';
    status.setAttribute('data-shown', shown);
    status.setAttribute('data-total', rows.length);
    $('eg-diffs').setAttribute('data-sort', state.sort + ' ' + state.dir);
    if (quality) {
      var qcmp = qsorts[state.qsort], qsign = state.qdir === 'desc' ? -1 : 1;
      qrows.slice().sort(function (a, b) {
        return qsign * qcmp(a, b) || (Number(a.getAttribute('data-index')) - Number(b.getAttribute('data-index')));
      }).forEach(function (r) { $('eg-qbody').append(r); });
      document.querySelectorAll('#eg-qtable th[data-qsort]').forEach(function (th) {
        if (th.getAttribute('data-qsort') === state.qsort) th.setAttribute('data-dir', state.qdir);
        else th.removeAttribute('data-dir');
      });
      $('eg-qtable').setAttribute('data-sort', state.qsort + ' ' + state.qdir);
    }
  }
  document.querySelectorAll('#eg-diffs th[data-sort]').forEach(function (th) {
    th.addEventListener('click', function () {
      var key = th.getAttribute('data-sort');
      state.dir = state.sort === key && state.dir === 'asc' ? 'desc' : 'asc';
      state.sort = key;
      apply(); writeState();
    });
  });
  document.querySelectorAll('#eg-qtable th[data-qsort]').forEach(function (th) {
    th.addEventListener('click', function () {
      var key = th.getAttribute('data-qsort');
      state.qdir = state.qsort === key && state.qdir === 'asc' ? 'desc' : 'asc';
      state.qsort = key;
      apply(); writeState();
    });
  });
  $('eg-kind').addEventListener('change', function (e) { state.kind = e.target.value; apply(); writeState(); });
  $('eg-reason').addEventListener('change', function (e) { state.reason = e.target.value; apply(); writeState(); });
  $('eg-q').addEventListener('input', function (e) { state.q = e.target.value; apply(); writeState(); });
  window.addEventListener('hashchange', function () { state = readState(); apply(); });
  apply();
  document.body.setAttribute('data-ready', 'yes');
})();
)JS";

}  // namespace

ReasonSummary write_html_report(std::ostream& os, const Verification& v, const ReportOptions& opt,
                                const HtmlOptions& html) {
  // The JSON report as `verify --json` writes it, and per explained difference its picture and
  // certificate, in the same order.
  std::string pictures, extras = "[";
  std::size_t k = 0;
  std::ostringstream json;
  const ReasonSummary sum = write_json_report(json, v, opt, [&](const GraspExplanation& e, bool missing) {
    const Certificate cert = certify(v.set(), e.grasp);
    const std::string id = "eg-pic-" + std::to_string(k);
    std::string g;
    for (auto c : e.grasp) g += (g.empty() ? "" : ",") + std::to_string(c);
    extras += std::string(k ? ",\n" : "\n") + "{\"kind\": \"" + (missing ? "missing" : "extra") + "\", \"grasp\": [" + g + "]";
    if (k < html.max_pictures) {
      DrawOptions d;
      d.grasp = e.grasp;
      d.explanation = &e;
      d.certificate = &cert;
      d.caption = false;
      d.index_base = html.index_base;
      d.id = id;
      std::string svg = draw_svg(v.set(), d);
      if (svg.rfind("<?xml", 0) == 0) svg.erase(0, svg.find('\n') + 1);
      pictures += "<div class=\"picture\" id=\"" + id + "\" hidden>" + svg + "</div>\n";
      extras += ", \"picture\": \"" + id + "\"";
    }
    if (html.certificates) extras += ", \"certificate\": " + certificate_json_line(cert);
    extras += "}";
    ++k;
  });
  extras += "]";
  const std::string title = "exactgrasp verify: " + opt.contacts_name + (opt.grasps_name.empty() ? "" : " vs " + opt.grasps_name);
  std::string page;
  page += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  page += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  page += "<meta name=\"generator\" content=\"exactgrasp verify --html\">\n";
  page += "<title>" + xml_escape(title) + "</title>\n<style>" + std::string(kStyle) + "</style>\n</head>\n<body>\n";
  page += "<h1>exactgrasp verify</h1>\n<div class=\"source\" id=\"eg-source\"></div>\n";
  page += "<div class=\"counts\" id=\"eg-counts\"></div>\n<div class=\"verdict\" id=\"eg-verdict\"></div>\n";
  page += "<noscript><p>This page renders its report with inline JavaScript; the same content is in "
          "<code>verify --json</code>.</p></noscript>\n";
  page += "<section id=\"eg-summary\"><h2>Summary by reason</h2>\n<table id=\"eg-summary-table\"><thead><tr>"
          "<th>kind</th><th>reason</th><th>count</th><th>in words</th></tr></thead>"
          "<tbody id=\"eg-summary-body\"></tbody></table></section>\n";
  page += "<section><h2>Differences</h2>\n<div class=\"controls\">"
          "<label>kind <select id=\"eg-kind\"></select></label>"
          "<label>reason <select id=\"eg-reason\"></select></label>"
          "<label>search <input id=\"eg-q\" type=\"search\" placeholder=\"grasp, reason, words\"></label>"
          "<span id=\"eg-shown\"></span></div>\n";
  page += "<p class=\"note\">Click a column title to sort; click a picture to enlarge it. The margin sorts by "
          "its exact value (hover for it). The URL fragment keeps the filter and the order, e.g. "
          "<code>#kind=extra&amp;sort=margin&amp;dir=desc</code>. The JSON report (<code>verify --json</code>) is "
          "the machine interface.</p>\n<p class=\"note\" id=\"eg-table-note\"></p>\n";
  page += "<table id=\"eg-diffs\"><thead><tr><th data-sort=\"index\">#</th><th data-sort=\"kind\">kind</th>"
          "<th data-sort=\"grasp\">grasp</th><th data-sort=\"reason\">reason</th><th data-sort=\"margin\">margin</th>"
          "<th data-sort=\"line\">line</th><th>picture</th><th>why: the reason in words, the certificate</th></tr></thead>"
          "<tbody id=\"eg-diff-body\"></tbody></table></section>\n";
  page += "<section id=\"eg-quality\" hidden><h2>Quality: reported against exact</h2>\n"
          "<p id=\"eg-quality-head\"></p>\n<p class=\"note\">One row per listed grasp (verify --quality-column). "
          "<i>exact</i> is eps when it is rational, else its certified enclosure; a row is <b>off</b> when "
          "|reported - eps| exceeds the tolerance, decided exactly. The exact column sorts by the exact order of eps, "
          "the reported column by the exact rational; the fragment keeps the order as <code>qsort</code>, "
          "<code>qdir</code>.</p>\n<table id=\"eg-qtable\"><thead><tr><th data-qsort=\"index\">#</th>"
          "<th data-qsort=\"grasp\">grasp</th><th data-qsort=\"line\">line</th><th data-qsort=\"reported\">reported</th>"
          "<th data-qsort=\"exact\">exact</th><th>~eps</th><th data-qsort=\"off\">off</th></tr></thead>"
          "<tbody id=\"eg-qbody\"></tbody></table></section>\n";
  page += "<div id=\"eg-pictures\">\n";
  os << page;
  os << pictures;
  page = "</div>\n<script type=\"application/json\" id=\"eg-report\" data-pictures=\"" +
         std::to_string(html.max_pictures) + "\" data-base=\"" + std::to_string(html.index_base) + "\">" + script_safe(json.str()) +
         "</script>\n<script type=\"application/json\" id=\"eg-extras\">" + script_safe(extras) + "</script>\n";
  page += "<script>" + std::string(kScript) + "</script>\n</body>\n</html>\n";
  os << page;
  return sum;
}

}  // namespace exactgrasp
