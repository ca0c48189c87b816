"""Debian's Chromium, headless, on the explorer's page through selenium (`chromium`, `Page`):
for the screenshot of docs/figures/explorer.png (`screenshot`) and the browser test. The browser
and its driver are given by path, so Selenium Manager downloads nothing; the browser resolves
no host but 127.0.0.1, so the page must do with what the server serves."""

import contextlib
import tempfile
import threading
import time

CHROMIUM = "/usr/bin/chromium"
CHROMEDRIVER = "/usr/bin/chromedriver"
OPTIONS = (
    "--headless=new",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
    "--host-resolver-rules=MAP * ~NOTFOUND , EXCLUDE 127.0.0.1",
)


def chromium(user_data_dir, width=1500, height=1900, downloads=None):
    """A headless Chromium with a fresh profile in `user_data_dir`, saving what it downloads
    into the folder `downloads` (if given)."""
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for option in (*OPTIONS, f"--user-data-dir={user_data_dir}", f"--window-size={width},{height}"):
        options.add_argument(option)
    driver = webdriver.Chrome(service=Service(CHROMEDRIVER), options=options)
    if downloads is not None:
        driver.execute_cdp_cmd("Page.setDownloadBehavior", {"behavior": "allow", "downloadPath": str(downloads)})
    return driver


# Times a run in the page's clock: the click on Run, and the status line's change to a result.
CLOCK = """
document.getElementById('run').addEventListener('click', () => { window.runClicked = performance.now(); });
new MutationObserver(() => {
  if (/^(run #|cancelled|the run failed|not run)/.test(document.getElementById('status').innerText)) {
    window.runEnded = performance.now();
  }
}).observe(document.getElementById('status'), {childList: true, subtree: true, characterData: true});
"""


class Page:
    """The explorer's page in a driver: its fields by name, its buttons, what it shows."""

    def __init__(self, driver, url, timeout=20.0):
        self.driver, self.timeout = driver, timeout
        driver.get(url)
        self.wait(lambda: self.find("#run").is_enabled())
        driver.execute_script(CLOCK)

    def find(self, css):
        from selenium.webdriver.common.by import By

        return self.driver.find_element(By.CSS_SELECTOR, css)

    def wait(self, condition, timeout=None):
        """Waits until `condition()` is true (TimeoutError after `timeout` s)."""
        end = time.monotonic() + (timeout or self.timeout)
        while time.monotonic() < end:
            with contextlib.suppress(Exception):
                if condition():
                    return
            time.sleep(0.05)
        raise TimeoutError(f"the page did not get there in {timeout or self.timeout} s; status: {self.status()!r}")

    def set(self, name, text):
        """Types `text` into the case's field `name` (after clearing it)."""
        self.type(f".field-{name} input", text)

    def type(self, css, text):
        """Types `text` into the input `css` (after clearing it)."""
        from selenium.webdriver.common.keys import Keys

        field = self.find(css)
        field.send_keys(Keys.CONTROL, "a")
        field.send_keys(Keys.DELETE)
        if text:
            field.send_keys(text)

    def message(self, name):
        return self.find(f".message-{name}").text

    def status(self):
        with contextlib.suppress(Exception):
            return self.find("#status").text
        return ""

    def click(self, button):
        self.find(f"#{button}").click()

    def run(self, timeout=None):
        """Runs the case of the fields and waits until the run has ended; its status line."""
        before = self.status()
        self.click("run")
        self.wait(lambda: self.status() != before and not self.status().startswith(("starting", "running")), timeout)
        return self.status()

    def seconds(self):
        """The last run's time in the page's own clock: from the click on Run to its status
        line and figures (they come in one answer), s."""
        return self.driver.execute_script("return (window.runEnded - window.runClicked) / 1000;")

    def title(self, graph):
        """The title of a graph's figure as plotly holds it in the page."""
        return self.driver.execute_script(
            f"return document.querySelector('#{graph} .js-plotly-plot').layout.title.text;"
        )

    def summary(self):
        return self.find("#summary-text").text

    def traces(self, graph):
        """The names of the traces of a graph as plotly holds them in the page."""
        return self.driver.execute_script(
            f"return document.querySelector('#{graph} .js-plotly-plot').data.map(d => d.name);"
        )

    def resources(self):
        """Every address the page has loaded."""
        return self.driver.execute_script("return performance.getEntriesByType('resource').map(e => e.name);")


def screenshot(path, fmu_dirs=(), feed="0.4"):
    """Serves the explorer on a free port of 127.0.0.1, runs the default case and the default
    with feed `feed` in a headless Chromium and saves the page as the PNG `path`."""
    from screen_fmu.explorer.serve import serve

    server = serve("127.0.0.1", 0, fmu_dirs, announce=False)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    try:
        with tempfile.TemporaryDirectory() as profile:
            driver = chromium(profile, 1500, 1415)
            try:
                page = Page(driver, f"http://127.0.0.1:{server.server_port}/", timeout=120)
                page.run()
                page.set("feed_ratio", feed)
                page.run()
                time.sleep(1.0)  # the figures drawn
                driver.save_screenshot(str(path))
            finally:
                driver.quit()
    finally:
        server.shutdown()
