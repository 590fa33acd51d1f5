# SPDX-License-Identifier: Apache-2.0
# The page of msum serve in headless Chromium (run by serve_page.sh): two examples summed, the area
# and vertex count shown equal the CLI's, the arrangement layer toggled, an invalid file's error shown.
import sys

from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.by import By
from selenium.webdriver.support.ui import Select, WebDriverWait

url, area, vertices, bad_file, screenshot = sys.argv[1:6]
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL: " + what, file=sys.stderr)


options = webdriver.ChromeOptions()
for flag in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--window-size=1400,1150"):
    options.add_argument(flag)
driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)
try:
    wait = WebDriverWait(driver, 30)
    driver.get(url)
    wait.until(lambda d: len(d.find_elements(By.CSS_SELECTOR, "#example-q option")) > 2)
    Select(driver.find_element(By.ID, "example-p")).select_by_value("fig5.dat")
    wait.until(lambda d: d.find_element(By.ID, "name-p").text == "fig5.dat")
    Select(driver.find_element(By.ID, "example-q")).select_by_value("fig5_q.dat")
    wait.until(lambda d: d.find_element(By.ID, "stat-area").text != "")
    wait.until(lambda d: not d.find_element(By.ID, "busy").is_displayed())
    shown_area = driver.find_element(By.ID, "stat-area").text
    shown_vertices = driver.find_element(By.ID, "stat-vertices").text
    check(shown_area == area, f"the page shows area {shown_area}, the CLI {area}")
    check(shown_vertices == vertices, f"the page shows {shown_vertices} vertices, the CLI {vertices}")

    layer = "#world g[data-layer='arrangement']"
    check(driver.find_element(By.CSS_SELECTOR, layer).get_attribute("display") == "none",
          "the arrangement layer starts hidden")
    driver.find_element(By.ID, "layer-arrangement").click()
    check(driver.find_element(By.CSS_SELECTOR, layer).get_attribute("display") == "inline",
          "the arrangement layer shows once toggled")
    check(len(driver.find_elements(By.CSS_SELECTOR, layer + " path")) > 0, "the arrangement layer has edges")
    driver.save_screenshot(screenshot)

    driver.find_element(By.ID, "file-p").send_keys(bad_file)
    wait.until(lambda d: d.find_element(By.ID, "error-p").text != "")
    error = driver.find_element(By.ID, "error-p").text
    check("crosses" in error and "exit status 3" in error, f"the invalid file's error is shown beside P: {error!r}")
    check(driver.find_element(By.ID, "stat-area").text == "", "no stale result stays after the error")
finally:
    driver.quit()
sys.exit(1 if failures else 0)
