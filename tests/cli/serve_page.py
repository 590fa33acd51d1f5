# SPDX-License-Identifier: Apache-2.0
# The page of msum serve in headless Chromium (run by serve_page.sh): two examples summed, the area
# and vertex count shown equal the CLI's, the arrangement layer toggled, two methods side by side
# (each view's counts equal the CLI's), a collection's feature chosen, an invalid file's error
# shown, a rod (a two-point LINESTRING) summed and drawn as a line, a polygon drawn, edited into a
# self-intersecting one (its error shown), undone and edited.
import json
import subprocess
import sys

from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.common.by import By
from selenium.webdriver.common.keys import Keys
from selenium.webdriver.support.ui import Select, WebDriverWait

url, area, vertices, bad_file, screenshot, msum, examples, tmp = sys.argv[1:9]
failures = []


def cli_sum(*args):
    """What msum sum ... --format json prints, parsed."""
    out = subprocess.run([msum, "sum", *args, "--format", "json"], check=True, capture_output=True, text=True)
    return json.loads(out.stdout)


def text_of(element_id):
    return driver.find_element(By.ID, element_id).text


def caption(which, stat):
    return driver.find_element(By.CSS_SELECTOR, f"#caption-{which} td[data-stat='{stat}']").text


def idle(d):
    return not d.find_element(By.ID, "busy").is_displayed()


def click_world(x, y, shift=False):
    """Clicks the main view where the world point (x, y) is drawn."""
    svg = driver.find_element(By.ID, "view")
    sx, sy, w, h = driver.execute_script(
        "const r = arguments[0].getBoundingClientRect(); return [...toScreen(arguments[1], arguments[2]), r.width, r.height];",
        svg, x, y)
    chain = ActionChains(driver)
    if shift:
        chain.key_down(Keys.SHIFT)
    chain.move_to_element_with_offset(svg, sx - w / 2, sy - h / 2).click()
    if shift:
        chain.key_up(Keys.SHIFT)
    chain.perform()


def drag_world(x0, y0, x1, y1):
    svg = driver.find_element(By.ID, "view")
    a = driver.execute_script("return toScreen(arguments[0], arguments[1])", x0, y0)
    b = driver.execute_script("return toScreen(arguments[0], arguments[1])", x1, y1)
    w, h = svg.size["width"], svg.size["height"]
    (ActionChains(driver).move_to_element_with_offset(svg, a[0] - w / 2, a[1] - h / 2).click_and_hold()
     .move_by_offset((b[0] - a[0]) / 2, (b[1] - a[1]) / 2).move_by_offset((b[0] - a[0]) / 2, (b[1] - a[1]) / 2)
     .release().perform())


def drawn_text():
    return driver.execute_script("return state.inputs.p && state.inputs.p.text")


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

    # Two methods side by side: the left view auto, the right one the decomposition with slab
    # pieces and the arrangement union; each view's counts are the CLI's for its options.
    fig5, fig5_q = examples + "/fig5.dat", examples + "/fig5_q.dat"
    left = cli_sum(fig5, fig5_q)["stats"]
    right_json = cli_sum(fig5, fig5_q, "--method", "decomposition", "--decomposition-p", "slab", "--union", "arrangement")
    right = right_json["stats"]
    driver.find_element(By.ID, "compare").click()
    Select(driver.find_element(By.ID, "method-b")).select_by_value("decomposition")
    Select(driver.find_element(By.ID, "decomposition-p-b")).select_by_value("slab")
    Select(driver.find_element(By.ID, "union-b")).select_by_value("arrangement")
    expected_right = f"{right['arrangement_vertices']} / {right['arrangement_edges']} / {right['arrangement_faces']}"
    wait.until(lambda d: idle(d) and caption("b", "arrangement") == expected_right)
    expected_left = f"{left['arrangement_vertices']} / {left['arrangement_edges']} / {left['arrangement_faces']}"
    check(caption("a", "arrangement") == expected_left,
          f"the left view's arrangement is {caption('a', 'arrangement')}, the CLI's {expected_left}")
    check(caption("b", "pieces") == f"{right['pieces_p']} / {right['pieces_q']}",
          f"the right view's pieces are {caption('b', 'pieces')}, the CLI's {right['pieces_p']} / {right['pieces_q']}")
    check(caption("a", "area") == area and caption("b", "area") == right_json["area"] == area,
          f"both views show the CLI's area {area}: {caption('a', 'area')}, {caption('b', 'area')}")
    check(caption("b", "method").startswith("decomposition (slab / "), f"the right view says what ran: {caption('b', 'method')}")
    check(driver.find_element(By.ID, "view-b").is_displayed(), "the right view is shown")
    check(len(driver.find_elements(By.CSS_SELECTOR, "#world-b g[data-layer='arrangement'] path")) > 0,
          "the right view draws its arrangement")
    driver.find_element(By.CSS_SELECTOR, "#layers input[data-layer='pieces-p']").click()
    shown_count = driver.find_element(By.CSS_SELECTOR, "#layers .count[data-count='pieces-p']").text
    check(shown_count == f"({left['pieces_p']} / {right['pieces_p']})", f"the layer count gives both views: {shown_count}")
    shown_pieces = driver.find_elements(By.CSS_SELECTOR, "#world-b g[data-layer='pieces-p'][display='inline'] path")
    check(len(shown_pieces) == right["pieces_p"], f"the right view draws P's {right['pieces_p']} pieces: {len(shown_pieces)}")
    driver.save_screenshot(screenshot.replace(".png", "_compare.png"))
    # The right view's own error is shown as the right view's; the left view stays.
    Select(driver.find_element(By.ID, "decomposition-p-b")).select_by_value("none")
    wait.until(lambda d: idle(d) and d.find_element(By.ID, "error-p").text != "")
    error = text_of("error-p")
    check(error.startswith("right view: fig5.dat: polygon 0: decomposition 'none' takes only convex polygons"),
          f"the right view's error is beside P and says whose: {error!r}")
    check(text_of("stat-area") == area, f"the left view's result stays: area {text_of('stat-area')}")
    driver.find_element(By.ID, "compare").click()
    wait.until(lambda d: not d.find_element(By.ID, "view-b").is_displayed())

    # A FeatureCollection: the selector lists its features; choosing one sums that one.
    shapes = examples + "/shapes.geojson"
    Select(driver.find_element(By.ID, "example-p")).select_by_value("shapes.geojson")
    wait.until(lambda d: d.find_element(By.ID, "feature-p").is_displayed())
    labels = [o.text for o in Select(driver.find_element(By.ID, "feature-p")).options]
    check(labels == ["0: triangle", "1: square", "2: ell"], f"the feature selector lists the features: {labels}")
    ell = cli_sum(shapes, fig5_q, "--feature", "name=ell")["area"]
    Select(driver.find_element(By.ID, "feature-p")).select_by_value("2")
    wait.until(lambda d: idle(d) and text_of("stat-area") == ell)
    check(text_of("stat-area") == ell, f"feature 2 of shapes.geojson + fig5_q: area {text_of('stat-area')}, the CLI's {ell}")

    # A rod as Q: the sum is the CLI's, and Q is drawn as one thick line (not a polygon).
    rod = tmp + "/rod.wkt"
    with open(rod, "w") as f:
        f.write("LINESTRING (0 0, 3 1)\n")
    ell_rod = cli_sum(shapes, rod, "--feature", "name=ell")["area"]
    driver.find_element(By.ID, "file-q").send_keys(rod)
    wait.until(lambda d: idle(d) and text_of("stat-area") == ell_rod)
    check(text_of("stat-area") == ell_rod, f"ell + rod: area {text_of('stat-area')}, the CLI's {ell_rod}")
    segments = driver.find_elements(By.CSS_SELECTOR, "#world g[data-layer='q'] path[data-operand='segment']")
    check(len(segments) == 1, f"the rod is drawn as one segment: {len(segments)}")
    Select(driver.find_element(By.ID, "example-q")).select_by_value("fig5_q.dat")
    wait.until(lambda d: d.find_element(By.ID, "name-q").text == "fig5_q.dat")
    wait.until(lambda d: idle(d))

    driver.find_element(By.ID, "file-p").send_keys(bad_file)
    wait.until(lambda d: d.find_element(By.ID, "error-p").text != "")
    error = driver.find_element(By.ID, "error-p").text
    check("crosses" in error and "exit status 3" in error, f"the invalid file's error is shown beside P: {error!r}")
    check(driver.find_element(By.ID, "stat-area").text == "", "no stale result stays after the error")

    # Drawing P: four clicks on the grid and a click on the first vertex close a 6 x 4 rectangle.
    driver.find_element(By.ID, "draw-p").click()
    wait.until(lambda d: d.find_element(By.ID, "editor-bar").is_displayed())
    check(not driver.find_element(By.ID, "features-p").is_displayed(), "no feature selector for a drawing")
    for x, y in [(0.2, -0.1), (6, 0), (5.9, 4.2), (0, 4), (0, 0)]:  # off-grid clicks snap
        click_world(x, y)
    rectangle = "POLYGON ((0 0, 6 0, 6 4, 0 4, 0 0))\n"
    wait.until(lambda d: drawn_text() == rectangle)
    with open(tmp + "/rectangle.wkt", "w") as f:
        f.write(rectangle)
    rectangle_area = cli_sum(tmp + "/rectangle.wkt", fig5_q)["area"]
    wait.until(lambda d: idle(d) and text_of("stat-area") == rectangle_area)
    check(text_of("name-p") == "drawn-p.wkt", f"the drawing is P: {text_of('name-p')}")
    check(text_of("stat-area") == rectangle_area, f"drawn rectangle + fig5_q: area {text_of('stat-area')}, the CLI's {rectangle_area}")

    # Dragging (6, 4) to (6, -4) makes the ring cross itself: the server's message beside P.
    drag_world(6, 4, 6, -4)
    wait.until(lambda d: d.find_element(By.ID, "error-p").text != "")
    error = text_of("error-p")
    check("drawn-p.wkt" in error and "crosses" in error and "exit status 3" in error,
          f"the self-intersecting drawing's error is shown beside P: {error!r}")
    check(drawn_text() == "POLYGON ((0 0, 6 0, 6 -4, 0 4, 0 0))\n", f"the dragged ring: {drawn_text()!r}")

    # Undo brings the rectangle back; clicking an edge adds a vertex; shift-click deletes one.
    driver.find_element(By.ID, "editor-undo").click()
    wait.until(lambda d: idle(d) and text_of("stat-area") == rectangle_area)
    check(text_of("error-p") == "", "no error once the drawing is valid again")
    click_world(3, 0)
    wait.until(lambda d: drawn_text() == "POLYGON ((0 0, 3 0, 6 0, 6 4, 0 4, 0 0))\n")
    click_world(0, 4, shift=True)
    wait.until(lambda d: drawn_text() == "POLYGON ((0 0, 3 0, 6 0, 6 4, 0 0))\n")
    with open(tmp + "/triangle.wkt", "w") as f:
        f.write(drawn_text())
    triangle_area = cli_sum(tmp + "/triangle.wkt", fig5_q)["area"]
    wait.until(lambda d: idle(d) and text_of("stat-area") == triangle_area)
    check(text_of("stat-area") == triangle_area, f"edited drawing + fig5_q: area {text_of('stat-area')}, the CLI's {triangle_area}")
    driver.find_element(By.ID, "editor-done").click()
    check(not driver.find_element(By.ID, "editor-bar").is_displayed(), "done ends the drawing mode")
    driver.save_screenshot(screenshot.replace(".png", "_drawn.png"))
finally:
    driver.quit()
sys.exit(1 if failures else 0)
