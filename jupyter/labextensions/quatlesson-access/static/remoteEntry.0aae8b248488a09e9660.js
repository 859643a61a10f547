/*
 * quatlesson-access: the quaternion course's widgets, named for screen readers.
 * A JupyterLab 4 extension written by hand: there is nothing to build.
 *
 * Why. ipywidgets 8 draws a slider's handle with noUiSlider, a <div role="slider"> that
 * the description beside it (a <label>) is not tied to: a screen reader says "slider, 90",
 * not what the slider changes, and noUiSlider's value text is "90.00", without the unit.
 * The number box beside it, where a value can be typed, has no name either, nor have the
 * Play widget's buttons (icons only). ipympl (%matplotlib widget) draws a figure on a
 * <canvas>, which has no text at all, beside a toolbar of icons whose words are only in
 * their tooltips.
 *
 * What it does. It watches the page (a MutationObserver) and, wherever widgets appear or
 * change:
 *   - it names each slider handle, and the number box beside it, by the slider's
 *     description (aria-label "angle θ (°)"), describes them by the slider's tooltip
 *     (aria-description "angle θ (°): an angle in degrees, from -360 to 360"), and gives
 *     the handle, as its value text, the number shown beside it with the unit the
 *     description ends with (aria-valuetext "90°");
 *   - it names a Play widget's buttons "play" (or "pause" while playing), "stop" and
 *     "repeat" (pressed or not), and each button of an ipympl toolbar by the first line
 *     of its tooltip ("Reset original view");
 *   - it makes the picture of each course widget view (an ipympl canvas, or the <img> of
 *     an Image widget) an image named by the words of the view's live region (the text
 *     above the numbers, made by quatlesson.widgets._frame.readout_html), and renames it
 *     each time those words change.
 *
 * How JupyterLab loads it. package.json's jupyterlab._build.load names this file. The
 * page runs it, then calls init(shareScope) and get("./extension") of
 * window._JUPYTERLAB["quatlesson-access"]: what a webpack "federated" build defines. It
 * shares no module with JupyterLab, so init has nothing to do.
 *
 * After editing, rename this file remoteEntry.<the first 20 hex digits of its SHA-256>.js
 * and put the new name in package.json (a browser may keep a file it has seen under an
 * unchanged name); tests/test_lab_extension.py checks it and says the name.
 */
(function () {
  "use strict";

  const EXTENSION = "quatlesson-access";
  // Widgets are looked up by class name (getElementsByClassName): in a page of 10,000
  // elements that is a hundred times faster than a CSS selector, and a pass runs often.
  const SLIDER = "widget-slider";
  const PLAY = "widget-play";
  const IMAGE = "widget-image"; // an Image widget's <img>
  const CANVASES = "jupyter-matplotlib-canvas-div"; // an ipympl figure's canvases
  const FIGURE_BUTTON = "jupyter-matplotlib-button";
  const BOXES = ".widget-box"; // ipywidgets' VBox and HBox: a view is one
  // Where widgets are shown: a change anywhere else (typing in a cell...) is not looked at.
  const OUTPUTS = ".jp-OutputArea, .jupyter-widgets";

  /** The unit a slider's description ends with, in brackets: "angle θ (°)" gives "°". */
  function unitOf(description) {
    const unit = /\(([^()\s]{1,5})\)$/.exec(description);
    return unit ? unit[1] : "";
  }

  /** A value with its unit, as it is read out: "90°", "2 s", or "0.50" with none. */
  function withUnit(value, unit) {
    if (!unit) {
      return value;
    }
    return unit === "°" ? value + unit : value + " " + unit;
  }

  /** Set an attribute only when it changes: each change is a mutation the observer sees. */
  function setAttribute(element, name, value) {
    if (element.getAttribute(name) !== value) {
      element.setAttribute(name, value);
    }
  }

  /** Name an ipywidgets slider's handle(s) and number box; give one handle its value text. */
  function nameSlider(slider) {
    const label = slider.querySelector(".widget-label");
    const description = label ? label.textContent.trim() : "";
    if (!description) {
      return; // a slider without a description: nothing true to name it by
    }
    // ipywidgets writes a missing tooltip as the title "null".
    const tooltip = label.title && label.title !== "null" ? label.title : "";
    const handles = slider.querySelectorAll(".noUi-handle");
    const readout = slider.querySelector(".widget-readout");
    const controls = readout ? [...handles, readout] : [...handles];
    for (const control of controls) {
      setAttribute(control, "aria-label", description);
      if (tooltip) {
        setAttribute(control, "aria-description", tooltip);
      }
    }
    if (readout) {
      setAttribute(readout, "role", "textbox"); // it is editable: a value can be typed
    }
    const value = readout ? readout.textContent.trim() : "";
    if (handles.length === 1 && value) {
      setAttribute(handles[0], "aria-valuetext", withUnit(value, unitOf(description)));
    }
  }

  /** Name a Play widget's buttons: play (pause while playing), stop, repeat (pressed?). */
  function namePlay(play) {
    const [playPause, stop, repeat] = play.querySelectorAll("button");
    if (playPause) {
      const playing = !!playPause.querySelector(".fa-pause");
      setAttribute(playPause, "aria-label", playing ? "pause" : "play");
    }
    if (stop) {
      setAttribute(stop, "aria-label", "stop");
    }
    if (repeat) {
      setAttribute(repeat, "aria-label", "repeat");
      setAttribute(repeat, "aria-pressed", String(repeat.classList.contains("mod-active")));
    }
  }

  /** Name an ipympl toolbar button by its tooltip's first line (the rest says how to use it). */
  function nameFigureButton(button) {
    if (button.title) {
      setAttribute(button, "aria-label", button.title.split("\n")[0]);
    }
  }

  /** The live region of the widget view a picture belongs to (the nearest box holding
   * one), or null: a picture outside a box of widgets keeps the names it has. */
  function liveRegionOf(picture) {
    for (let box = picture.closest(BOXES); box; box = box.parentElement.closest(BOXES)) {
      const live = box.querySelector("[aria-live]");
      if (live) {
        return live;
      }
    }
    return null;
  }

  /** Name a view's picture by the words of its live region, as they are now. */
  function namePicture(picture) {
    const live = liveRegionOf(picture);
    if (!live) {
      return;
    }
    // The words are the paragraph above the numbers; without one the region shows an
    // error, and the picture (left as it was) keeps its name.
    const words = live.querySelector("p");
    const name = (words || live).textContent.trim();
    const named = picture.hasAttribute("aria-label") || picture.hasAttribute("alt");
    if (!name || (!words && named)) {
      return;
    }
    if (picture.tagName === "IMG") {
      setAttribute(picture, "alt", name);
    } else {
      setAttribute(picture, "role", "img");
      setAttribute(picture, "aria-label", name);
    }
  }

  /** Name an ipympl figure's canvas as a picture; hide its overlays (the zoom box's). */
  function nameCanvases(holder) {
    const [canvas, ...overlays] = holder.getElementsByTagName("canvas");
    if (canvas) {
      namePicture(canvas);
    }
    overlays.forEach((overlay) => setAttribute(overlay, "aria-hidden", "true"));
  }

  /** Every element of the page with this class. */
  function all(className) {
    return Array.from(document.getElementsByClassName(className));
  }

  /** Name every slider, Play widget, figure button and view picture in the page. */
  function nameAll() {
    all(SLIDER).forEach(nameSlider);
    all(PLAY).forEach(namePlay);
    all(FIGURE_BUTTON).forEach(nameFigureButton);
    all(IMAGE).forEach(namePicture);
    all(CANVASES).forEach(nameCanvases);
  }

  /** Does this change concern widgets: inside an output, or bringing one (a cell shown)? */
  function concernsWidgets(record) {
    const target = record.target instanceof Element ? record.target : record.target.parentElement;
    if (!target) {
      return false;
    }
    if (record.type === "attributes" && record.attributeName === "class") {
      return !!target.closest("." + PLAY); // a Play's icon says playing, or not
    }
    if (target.closest(OUTPUTS)) {
      return true;
    }
    return Array.from(record.addedNodes).some(
      (node) => node instanceof Element && node.getElementsByClassName("jupyter-widgets").length
    );
  }

  const plugin = {
    id: EXTENSION + ":names",
    description: "Names the course's sliders, buttons and live pictures for screen readers.",
    autoStart: true,
    activate: () => {
      // noUiSlider rewrites aria-valuetext at each move: watch it, a Play's classes, and
      // every new node, number and live region. The names are set before the browser
      // paints, so a screen reader reads the new ones.
      const observer = new MutationObserver((records) => {
        if (records.some(concernsWidgets)) {
          nameAll();
        }
      });
      observer.observe(document.body, {
        subtree: true,
        childList: true,
        characterData: true,
        attributes: true,
        attributeFilter: ["aria-valuetext", "class"],
      });
      nameAll();
    },
  };

  window._JUPYTERLAB = window._JUPYTERLAB || {};
  window._JUPYTERLAB[EXTENSION] = {
    init: () => Promise.resolve(),
    get: (module) =>
      module === "./extension"
        ? Promise.resolve(() => ({ __esModule: true, default: [plugin] }))
        : Promise.reject(new Error(`${EXTENSION} has no module ${module}`)),
  };
})();
