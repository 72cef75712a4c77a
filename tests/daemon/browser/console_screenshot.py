"""Take docs/console.png: the console during a grasp, after a question and an offer it accepted.

    python tests/daemon/browser/console_screenshot.py [OUT.png]

Starts the sim daemon of the browser tests (pybullet arm, real trees, the model doubled), talks
to it from headless Chromium, and saves the page while the arm reaches for the object.
"""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

from console_browser import SimDaemon, launch, missing

REPO = Path(__file__).resolve().parents[3]
RUNNING_GRASP_STEP = """() => [...document.querySelectorAll('#tree-view .node.status-RUNNING .name')]
    .some(n => ['move_to_pregrasp', 'approach', 'close_gripper', 'lift'].includes(n.textContent))"""


def poll(page, expression: str, timeout_s: float = 60.0) -> None:
    deadline = time.monotonic() + timeout_s
    while not page.evaluate(expression):
        if time.monotonic() > deadline:
            raise SystemExit(f"console_screenshot: not true within {timeout_s} s: {expression}")
        time.sleep(0.05)


def main(out: Path) -> int:
    reason = missing()
    if reason:
        print(f"console_screenshot: {reason}", file=sys.stderr)
        return 1
    from playwright.sync_api import sync_playwright

    with tempfile.TemporaryDirectory() as tmp:
        daemon = SimDaemon(Path(tmp) / "state")
        try:
            daemon.wait_for_first_look()
            with sync_playwright() as playwright:
                context = launch(playwright, Path(tmp) / "profile", viewport=(1500, 900))
                page = context.new_page()
                page.goto(daemon.url)
                poll(page, "() => document.getElementById('connection').dataset.state === 'up'")
                for text, wait_for in (("hello, what can you see on the table?", "I can see"),
                                       ("I am thirsty", "Would you like the")):
                    page.fill("#chat-input", text)
                    page.press("#chat-input", "Enter")
                    page.locator(".bubble.robot:not(.working)", has_text=wait_for).last.wait_for(timeout=30_000)
                page.locator(".offer-buttons button.yes").click()
                poll(page, RUNNING_GRASP_STEP)
                poll(page, "() => document.getElementById('robot-moving').textContent === 'moving'")
                page.locator("#tree-view .node.status-RUNNING").last.click()
                time.sleep(0.6)  # one more status poll, so the details show the running node's feedback
                page.screenshot(path=str(out))
                context.close()
        finally:
            daemon.stop()
    print(f"console_screenshot: wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main(Path(sys.argv[1]) if len(sys.argv) > 1 else REPO / "docs" / "console.png"))
