"""Headless Chromium for the browser tests: Debian's chromium driven by its chromedriver through selenium, offline
(no network is there), with a fresh profile. Run as a script, it takes a screenshot of a page:

    .venv/bin/python tests/support/browser.py PAGE.html[#ID] OUT.png [WIDTH HEIGHT]
"""

import contextlib
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

CHROMIUM, CHROMEDRIVER = "/usr/bin/chromium", "/usr/bin/chromedriver"
# No network, no first-run or background traffic; software WebGL (SwiftShader), which Chromium now wants asked
# for by name, so that Meshcat's canvas renders without a GPU.
FLAGS = ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--enable-unsafe-swiftshader", "--use-angle=swiftshader")


def available() -> bool:
    return Path(CHROMIUM).exists() and Path(CHROMEDRIVER).exists()


@contextlib.contextmanager
def headless_chromium(width: int = 1400, height: int = 1000):
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    with tempfile.TemporaryDirectory(prefix="chromium-profile-") as profile:
        options = webdriver.ChromeOptions()
        options.binary_location = CHROMIUM
        for flag in (*FLAGS, f"--user-data-dir={profile}", f"--window-size={width},{height}"):
            options.add_argument(flag)
        options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
        driver = webdriver.Chrome(service=Service(CHROMEDRIVER), options=options)
        try:
            yield driver
        finally:
            driver.quit()


def open_page(driver, path: Path, fragment: str = "") -> None:
    driver.get(Path(path).resolve().as_uri() + (f"#{fragment}" if fragment else ""))


def console_errors(driver) -> list[str]:
    """What the page logged as errors (console.error, failed loads, uncaught exceptions) since the last call."""
    return [entry["message"] for entry in driver.get_log("browser") if entry["level"] == "SEVERE"]


def screenshot(driver) -> np.ndarray:
    """The window's pixels, RGB."""
    import cv2

    png = np.frombuffer(driver.get_screenshot_as_png(), np.uint8)
    return cv2.cvtColor(cv2.imdecode(png, cv2.IMREAD_COLOR), cv2.COLOR_BGR2RGB)


def page_checks(driver) -> dict:
    """What a page shows at the window's size, once its images have loaded: its width and the window's
    (`scroll_width`, `inner_width`), each image's alt text and natural width, and its text (folded parts too)."""
    images = wait_for(lambda: driver.execute_script(
        "const images = [...document.images];"
        "return images.every(i => i.complete) ? images.map(i => [i.alt, i.naturalWidth]) : null;"))
    width, inner, text = driver.execute_script(
        "return [document.documentElement.scrollWidth, window.innerWidth, document.body.textContent];")
    return {"scroll_width": width, "inner_width": inner, "images": images or [], "text": text}


def wait_for(condition, timeout: float = 20.0, every: float = 0.25):
    """The first truthy value of condition() within timeout seconds, else the last one."""
    deadline = time.monotonic() + timeout
    while True:
        value = condition()
        if value or time.monotonic() > deadline:
            return value
        time.sleep(every)


if __name__ == "__main__":
    page, out, *size = sys.argv[1:]
    path, _, fragment = page.partition("#")
    with headless_chromium(*(int(s) for s in size)) as browser:
        open_page(browser, Path(path), fragment)
        time.sleep(2)
        browser.save_screenshot(out)
        for message in console_errors(browser):
            print(message)
