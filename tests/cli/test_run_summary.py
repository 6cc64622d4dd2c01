"""homekb run's text summary of a search: places looked at apart from those skipped."""

from __future__ import annotations

from homekb.commands.run import search_line

KB = "http://example.org/home#"


def _entry(place: str, action: str, found: bool = False, skipped: str | None = None) -> dict:
    entry = {"place": KB + place, "action": action, "found": found}
    if skipped:
        entry["skipped"] = skipped
    return entry


def test_a_skipped_container_is_not_counted_as_searched():
    search = {"target": KB + "Ball1", "plan": [{}, {}, {}, {}],
              "searched": [_entry("Table1", "inspect"),
                           _entry("Drawer50", "open", skipped="not opened"),
                           _entry("Shelf2", "inspect", found=True)]}
    assert search_line(search) == (
        "searched 2 of 4 planned places for Ball1 (1 not looked at): inspect Table1, "
        "open Drawer50 (not looked at: not opened), inspect Shelf2 (found)")


def test_a_search_without_skips_says_nothing_of_them():
    search = {"target": KB + "Cup67", "plan": [{}, {}],
              "searched": [_entry("Drawer13", "open", found=True)]}
    assert search_line(search) == "searched 1 of 2 planned places for Cup67: open Drawer13 (found)"
