/* nblib book: small fixes on top of sphinx-book-theme 1.4 / pydata-sphinx-theme 0.20.
 *
 * 1. Sidebar buttons on a phone.  pydata-sphinx-theme (>= 0.17) attaches its
 *    "open the sidebar dialog" handler to the FIRST element with class
 *    .primary-toggle (.secondary-toggle), which is its own navbar button,
 *    hidden in this theme; the buttons a reader sees (the book theme's, in the
 *    article header) get no handler and do nothing at 390 px
 *    (pydata/pydata-sphinx-theme#2451, executablebooks/sphinx-book-theme#988).
 *    Every other toggle forwards its click to the first one, so both themes'
 *    own handlers (dialog on narrow screens, collapse on wide ones) run
 *    unchanged.  If a later release attaches handlers to every button, the
 *    forwarding stops the duplicate (capture phase, stopImmediatePropagation).
 * 2. A larger picture one tap away: every output image links to its file.
 */
(function () {
  "use strict";
  function forwardToggles(selector) {
    const toggles = Array.from(document.querySelectorAll(selector));
    const first = toggles[0];
    toggles.slice(1).forEach((button) => {
      button.addEventListener("click", (event) => {
        event.preventDefault();
        event.stopImmediatePropagation();
        first.click();
      }, true);
      button.dataset.nblibForwarded = "1";
    });
  }
  function linkImages() {
    document.querySelectorAll(".cell_output img").forEach((img) => {
      if (img.closest("a")) return;
      const link = document.createElement("a");
      link.href = img.getAttribute("src");
      link.className = "nblib-image-link";
      link.title = "Open the picture at full size";
      img.parentNode.insertBefore(link, img);
      link.appendChild(img);
    });
  }
  function ready() {
    forwardToggles(".primary-toggle");
    forwardToggles(".secondary-toggle");
    linkImages();
  }
  if (document.readyState === "loading") {
    document.addEventListener("DOMContentLoaded", ready);
  } else {
    ready();
  }
})();
