// The checks of .ci/browser-test: node browser-test.js REPORT_DIR SCREENSHOT.png
//
// Opens REPORT_DIR/index.html in Debian's headless Chromium and fails (exit 1, every problem
// listed) on:
// - a console message of type error, an uncaught page error, or a request that failed;
// - an embedded <svg> with zero width or height, or fewer embedded SVGs than SVG files in the
//   directory (each plot is written as a file and embedded);
// - a link that does not resolve: a relative link must name a non-empty file of the report
//   (a linked SVG is also opened and must render with a non-zero size), a #fragment must name
//   an element of the page, and nothing may point outside the report (it must work offline).
// It writes a full-page screenshot to SCREENSHOT.png.
"use strict";

const fs = require("fs");
const path = require("path");
const { chromium } = require("playwright-core");

// The flags Chromium needs on this machine kind (closed network, running as root); the
// profile is a fresh temporary directory that playwright creates for each launch.
const ARGS = [
  "--no-sandbox",
  "--disable-gpu",
  "--disable-quic",
  "--no-first-run",
  "--disable-background-networking",
  "--disable-component-update",
  "--disable-sync",
];

async function main() {
  const [dir, shot] = process.argv.slice(2);
  if (!dir || !shot) {
    throw new Error("usage: node browser-test.js REPORT_DIR SCREENSHOT.png");
  }
  const root = path.resolve(dir);
  const index = path.join(root, "index.html");
  const problems = [];
  const browser = await chromium.launch({
    executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
    headless: true,
    args: ARGS,
  });
  try {
    const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
    page.on("console", (m) => {
      if (m.type() === "error") problems.push(`console error: ${m.text()}`);
    });
    page.on("pageerror", (e) => problems.push(`page error: ${e.message}`));
    page.on("requestfailed", (r) =>
      problems.push(`failed to load ${r.url()}: ${r.failure() && r.failure().errorText}`),
    );
    const response = await page.goto("file://" + index, { waitUntil: "load" });
    if (response && !response.ok()) problems.push(`index.html: status ${response.status()}`);
    await page.screenshot({ path: shot, fullPage: true });

    const svgs = await page.$$eval("body svg", (els) =>
      els
        .filter((e) => !e.parentElement.closest("svg"))
        .map((e) => {
          const r = e.getBoundingClientRect();
          const figure = e.closest("figure");
          return { id: figure ? figure.id : "(no figure)", w: r.width, h: r.height };
        }),
    );
    for (const s of svgs) {
      if (!(s.w > 0 && s.h > 0)) problems.push(`embedded SVG ${s.id} renders ${s.w} x ${s.h}`);
    }
    const files = fs.readdirSync(root).filter((f) => f.endsWith(".svg"));
    if (svgs.length < files.length) {
      problems.push(`${svgs.length} embedded SVGs for ${files.length} SVG files`);
    }

    const links = await page.$$eval("a[href]", (as) => as.map((a) => a.getAttribute("href")));
    const ids = new Set(await page.$$eval("[id]", (els) => els.map((e) => e.id)));
    const linkedSvgs = new Set();
    for (const href of links) {
      if (href.startsWith("#")) {
        if (!ids.has(decodeURIComponent(href.slice(1)))) problems.push(`link ${href}: no such id`);
        continue;
      }
      if (/^[a-z][a-z0-9+.-]*:/i.test(href) || href.startsWith("/")) {
        problems.push(`link ${href} leaves the report`);
        continue;
      }
      const target = path.resolve(root, decodeURIComponent(href.split("#")[0]));
      if (!target.startsWith(root + path.sep)) {
        problems.push(`link ${href} leaves the report`);
      } else if (!fs.existsSync(target) || !fs.statSync(target).isFile()) {
        problems.push(`link ${href}: no such file`);
      } else if (fs.statSync(target).size === 0) {
        problems.push(`link ${href}: empty file`);
      } else if (target.endsWith(".svg")) {
        linkedSvgs.add(target);
      }
    }
    for (const target of linkedSvgs) {
      const p = await browser.newPage();
      p.on("console", (m) => {
        if (m.type() === "error") problems.push(`${path.basename(target)}: console error: ${m.text()}`);
      });
      await p.goto("file://" + target, { waitUntil: "load" });
      const box = await p.$eval("svg", (e) => {
        const r = e.getBoundingClientRect();
        return { w: r.width, h: r.height };
      });
      if (!(box.w > 0 && box.h > 0)) {
        problems.push(`${path.basename(target)} renders ${box.w} x ${box.h}`);
      }
      await p.close();
    }
    const size = fs.statSync(shot).size;
    if (size === 0) problems.push("the screenshot is empty");
    console.log(
      `browser test: ${svgs.length} embedded SVGs, ${links.length} links ` +
        `(${linkedSvgs.size} SVG files opened), screenshot ${shot} (${size} bytes)`,
    );
  } finally {
    await browser.close();
  }
  if (problems.length > 0) {
    for (const p of problems) console.error(`browser test: ${p}`);
    console.error(`browser test: ${problems.length} problems`);
    process.exit(1);
  }
  console.log("browser test: no console errors, every SVG renders, every link resolves");
}

main().catch((e) => {
  console.error(`browser test: ${e.stack || e}`);
  process.exit(1);
});
