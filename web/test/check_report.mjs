// Opens a flight report in headless Chromium and checks what a person would notice: the page
// loads without console errors, every plot and the 3D view have drawn something, and the 3D
// view responds to a drag. Usage: node test/check_report.mjs <report.html> [screenshot.png]
import { chromium } from "playwright-core";
import { pathToFileURL } from "node:url";

const [reportPath, screenshotPath] = process.argv.slice(2);
if (!reportPath) {
  console.error("usage: check_report.mjs <report.html> [screenshot.png]");
  process.exit(2);
}

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
  args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"],
});
const failures = [];
try {
  const page = await browser.newPage({ viewport: { width: 1400, height: 1000 } });
  const errors = [];
  page.on("console", msg => { if (msg.type() === "error") errors.push(msg.text()); });
  page.on("pageerror", err => errors.push(String(err)));
  page.on("request", req => {
    if (!req.url().startsWith("file:") && !req.url().startsWith("data:")) errors.push(`network request: ${req.url()}`);
  });
  await page.goto(pathToFileURL(reportPath).href);
  await page.waitForSelector("body[data-rendered=true]", { timeout: 20000 });

  // Number of distinct colours in a canvas: a blank or single-colour canvas has drawn nothing.
  const colours = id => page.evaluate(canvasId => {
    const c = document.getElementById(canvasId);
    const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
    const seen = new Set();
    for (let i = 0; i < d.length; i += 4 * 7) seen.add((d[i] << 16) | (d[i + 1] << 8) | d[i + 2]);
    return seen.size;
  }, id);
  for (const id of ["topview", "view3d", "distance", "speed", "stick", "battery"]) {
    const n = await colours(id);
    if (n < 4) failures.push(`canvas ${id} looks blank (${n} colours)`);
  }

  // The 3D view re-renders when dragged.
  const snapshot = () => page.evaluate(() => document.getElementById("view3d").toDataURL());
  const before = await snapshot();
  const box = await page.locator("#view3d").boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 120, box.y + box.height / 2 + 40, { steps: 5 });
  await page.mouse.up();
  if ((await snapshot()) === before) failures.push("the 3D view did not change when dragged");

  const cards = await page.locator(".card").count();
  if (cards < 8) failures.push(`only ${cards} summary cards`);
  if (screenshotPath) await page.screenshot({ path: screenshotPath, fullPage: true });
  failures.push(...errors.map(e => `console: ${e}`));
} finally {
  await browser.close();
}
if (failures.length) {
  console.error(failures.join("\n"));
  process.exit(1);
}
console.log("report renders: ok");
