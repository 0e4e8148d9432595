// ThirdEye's page shell: picks the build variant, opens the camera when the
// configuration asks for it, starts thirdeye-web with the URL's demo,
// ?set= overrides and calibration, and exposes window.thirdeye for tests:
//   thirdeye.ready     Promise: resolves once the demo draws, rejects on a startup error
//   thirdeye.markers() [{id, corners: [[x, y] x 4]}] of the frame shown (image pixels)
//   thirdeye.stats()   {frames, fps, stages: {name: {median, p95, mean, count}}, camera, js}
//   thirdeye.error     the last error text shown on the page, or null
//   thirdeye.variant   "simd-mt" or "plain"
// No tracking or GL logic lives here: the camera is played in a <video> that
// the program uploads as a texture itself (src/platform/web/camera.js).
(function () {
  'use strict';

  var params = new URLSearchParams(location.search);
  var page = document.body.dataset.page;
  var te = (window.thirdeye = { error: null, variant: null });
  var resolveReady, rejectReady;
  te.ready = new Promise(function (res, rej) { resolveReady = res; rejectReady = rej; });
  te.ready.catch(function () {}); // a startup error is shown on the page, not "uncaught"
  var started = false;

  function $(id) { return document.getElementById(id); }
  function setText(id, text) { var e = $(id); if (e) e.textContent = text; }

  // fatal (the default): the program stopped, so a pending ready rejects.
  function showError(text, fatal) {
    te.error = text;
    var e = $('error');
    if (e) { e.textContent = text; e.hidden = false; }
    console.error(text);
    if (!started && fatal !== false) rejectReady(new Error(text));
  }
  function showNotice(html) {
    var n = $('notice');
    if (!n) return;
    n.innerHTML = html;
    n.hidden = false;
  }

  // ---- which build: threads need cross-origin isolation (COOP/COEP) -----
  // The smallest module using a SIMD instruction (i8x16.popcnt).
  var simdProbe = new Uint8Array([0, 97, 115, 109, 1, 0, 0, 0, 1, 5, 1, 96, 0, 1, 123, 3, 2, 1, 0,
    10, 10, 1, 8, 0, 65, 0, 253, 15, 253, 98, 11]);
  function pickVariant() {
    var forced = params.get('variant');
    var simd = false;
    try { simd = WebAssembly.validate(simdProbe); } catch (e) { simd = false; }
    var mt = window.crossOriginIsolated === true && typeof SharedArrayBuffer !== 'undefined';
    var best = mt && simd ? 'simd-mt' : 'plain';
    if (forced === 'plain' || (forced === 'simd-mt' && best === 'simd-mt')) return forced;
    return best;
  }

  // ---- the camera -------------------------------------------------------
  var kCameraKey = 'thirdeye.camera'; // the picker's choice (a deviceId)

  function cameraWanted() {
    return params.getAll('set').some(function (s) {
      return /^\s*input\.mode\s*=\s*"?camera"?\s*;?\s*$/i.test(s);
    });
  }

  // Why there is no camera, in words the user can act on.
  function cameraProblem(err) {
    if (!window.isSecureContext)
      return 'Insecure context: the browser only gives the camera to pages served over https:// ' +
        '(or http://localhost). Open this page over https.';
    if (!navigator.mediaDevices || !navigator.mediaDevices.getUserMedia)
      return 'This browser (or in-app web view) has no camera access (no getUserMedia): open the ' +
        'page in Chrome, Firefox or Safari.';
    if (!err) return null;
    switch (err.name) {
    case 'NotAllowedError':
    case 'SecurityError':
      return 'Camera permission denied: allow the camera for this site (the camera icon in the ' +
        'address bar) and reload.';
    case 'NotFoundError':
    case 'OverconstrainedError':
      return 'No camera found: connect a camera and reload.';
    case 'NotReadableError':
    case 'AbortError':
      return 'The camera is in use by another program or could not start: close it there and ' +
        'reload.';
    default:
      return 'The camera could not start (' + err.name + ': ' + err.message + ').';
    }
  }

  function synthesisUrl() {
    var p = new URLSearchParams(location.search);
    var sets = p.getAll('set').filter(function (s) { return !/^\s*input\.mode\s*=/.test(s); });
    p.delete('set');
    sets.forEach(function (s) { p.append('set', s); });
    p.append('set', 'input.mode=synthetic');
    return location.pathname + '?' + p.toString();
  }

  function offerSynthetic(why) {
    te.cameraError = why;
    showNotice('<p id="camera-problem"></p><button id="use-synthetic" type="button">Run on the ' +
      'synthetic input (the built-in table scene)</button>');
    setText('camera-problem', why);
    $('use-synthetic').onclick = function () { location.href = synthesisUrl(); };
  }

  async function fillPicker(current) {
    var picker = $('camera-picker');
    if (!picker || !navigator.mediaDevices.enumerateDevices) return;
    var devices = (await navigator.mediaDevices.enumerateDevices())
      .filter(function (d) { return d.kind === 'videoinput'; });
    picker.innerHTML = '';
    devices.forEach(function (d, i) {
      var o = document.createElement('option');
      o.value = d.deviceId;
      o.textContent = d.label || 'camera ' + (i + 1);
      o.selected = d.deviceId === current;
      picker.appendChild(o);
    });
    picker.hidden = devices.length < 2;
    picker.onchange = function () {
      localStorage.setItem(kCameraKey, picker.value);
      location.reload();
    };
  }

  function constraints(deviceId) {
    var video = { width: { ideal: 1280 }, height: { ideal: 720 } };
    if (deviceId) video.deviceId = { exact: deviceId };
    else video.facingMode = { ideal: 'environment' }; // the rear camera on phones
    return { audio: false, video: video };
  }

  async function openCamera() {
    var problem = cameraProblem(null);
    if (problem) throw { teWhy: problem };
    var saved = localStorage.getItem(kCameraKey);
    var stream;
    try {
      stream = await navigator.mediaDevices.getUserMedia(constraints(saved));
    } catch (err) {
      if (!saved || err.name === 'NotAllowedError') throw { teWhy: cameraProblem(err) };
      localStorage.removeItem(kCameraKey); // the remembered camera is gone: any camera
      try {
        stream = await navigator.mediaDevices.getUserMedia(constraints(null));
      } catch (err2) {
        throw { teWhy: cameraProblem(err2) };
      }
    }
    var video = $('video');
    video.srcObject = stream;
    video.muted = true;
    video.playsInline = true;
    await video.play();
    var cam = { video: video, stream: stream, track: null, ended: false, fresh: true, lastTime: -1, jsMs: 0, frames: 0,
      callbackMs: 0, bitmapMs: 0, bitmap: null,
      useFrameCallback: 'requestVideoFrameCallback' in HTMLVideoElement.prototype,
      useBitmap: typeof createImageBitmap === 'function' };
    // Each new frame as an ImageBitmap, which the browser delivers later.
    // Uploading the <video> itself made the page wait while the browser
    // copied and converted the frame (57 ms a 1280x720 frame on SwiftShader);
    // uploading the bitmap took 0.2 ms (docs/web.md). The bitmap is made in
    // a worker from a VideoFrame (which takes no copy) where the browser
    // has both, one frame at a time; else on the page.
    var got = function (b) {
      var t1 = performance.now();
      if (cam.bitmap) cam.bitmap.close(); // never uploaded: a newer frame came
      cam.bitmap = b;
      cam.fresh = true;
      cam.bitmapMs = performance.now() - t1;
    };
    var worker = null, workerReady = false, inFlight = false;
    // This browser cannot use the worker: from the next frame on the page
    // makes the bitmaps itself.
    var dropWorker = function () {
      if (worker) worker.terminate();
      worker = null;
      inFlight = false;
    };
    if (cam.useBitmap && typeof VideoFrame === 'function' && typeof Worker === 'function') {
      try {
        worker = new Worker('frame-worker.js');
        worker.onmessage = function (e) {
          if (e.data === 'ready') {
            workerReady = true;
            return;
          }
          inFlight = false;
          if (e.data instanceof ImageBitmap) return got(e.data);
          dropWorker();
          cam.fresh = true;
        };
        // A worker that does not load (a host without the file) or fails.
        worker.onerror = dropWorker;
      } catch (e) {
        dropWorker();
      }
    }
    var takeBitmap = function () {
      if (worker && workerReady) {
        if (inFlight) return; // the worker is behind: this frame is skipped
        var frame = null;
        try {
          frame = new VideoFrame(video);
          worker.postMessage(frame, [frame]);
          inFlight = true;
          return;
        } catch (e) {
          // The frame cannot be wrapped or sent: a throw here would
          // otherwise recur every frame and freeze the picture.
          if (frame) frame.close();
          dropWorker();
        }
      }
      createImageBitmap(video, { imageOrientation: 'flipY' }).then(got, function () {
        cam.useBitmap = false; // this browser cannot: upload the element
        cam.fresh = true;
      });
    };
    cam.bitmapIn = function () { return !cam.useBitmap ? 'video' : worker && workerReady ? 'bitmap (worker)' : 'bitmap'; };
    if (cam.useFrameCallback) {
      var onFrame = function () {
        var t0 = performance.now();
        cam.frames++;
        video.requestVideoFrameCallback(onFrame);
        if (cam.useBitmap) takeBitmap();
        else cam.fresh = true;
        cam.callbackMs = performance.now() - t0;
      };
      video.requestVideoFrameCallback(onFrame);
    }
    // Portrait or landscape: the canvas takes the video's own aspect.
    var fitAspect = function () {
      if (video.videoWidth && video.videoHeight)
        $('canvas').style.aspectRatio = video.videoWidth + ' / ' + video.videoHeight;
    };
    video.addEventListener('resize', fitAspect);
    fitAspect();
    var track = (cam.track = stream.getVideoTracks()[0]);
    var settings = track.getSettings ? track.getSettings() : {};
    if (settings.deviceId) localStorage.setItem(kCameraKey, settings.deviceId);
    track.addEventListener('ended', function () {
      cam.ended = true; // no frame is taken after this (src/platform/web/camera.js)
      showNotice('<p id="camera-stopped">The camera stopped (unplugged, or the permission was ' +
        'revoked). The last frame stays; reload the page to start it again.</p>');
      te.cameraError = 'camera stopped';
    });
    document.addEventListener('visibilitychange', function () {
      if (!document.hidden && video.paused) video.play().catch(function () {});
    });
    fillPicker(settings.deviceId).catch(function () {});
    return cam;
  }

  // ---- calibration by URL -------------------------------------------------
  async function fetchCalibration(url) {
    try {
      var r = await fetch(url);
      if (!r.ok) throw new Error('HTTP ' + r.status + ' ' + r.statusText);
      return new Uint8Array(await r.arrayBuffer());
    } catch (e) {
      showError("calibration '" + url + "': cannot load it (" + e.message +
        '); using the generic camera from tracker.fov', false);
      return null;
    }
  }

  // ---- stats overlay --------------------------------------------------------
  var runtimeReady = false; // the exports exist only once the module is initialised
  function readJson(fn) {
    if (!runtimeReady || !window.Module || !Module[fn]) return null;
    return JSON.parse(Module.UTF8ToString(Module[fn]()));
  }
  te.markers = function () { return readJson('_te_web_markers_json') || []; };
  te.stats = function () {
    var s = readJson('_te_web_stats_json') || {};
    var cam = window.Module && Module.teCamera;
    if (cam) s.js = { perCameraFrameMs: cam.callbackMs + cam.bitmapMs + cam.jsMs, uploadMs: cam.jsMs,
      callbackMs: cam.callbackMs, bitmapMs: cam.bitmapMs, videoFrames: cam.frames, uploads: cam.uploads || 0,
      upload: cam.useFrameCallback ? cam.bitmapIn() : 'video' };
    return s;
  };
  function drawStats() {
    var box = $('stats');
    if (!box || box.hidden) return;
    var s = te.stats();
    var lines = [(s.fps || 0).toFixed(1) + ' fps, ' + (s.frames || 0) + ' frames, ' + te.variant];
    lines.push('stage            median    p95  (ms)');
    Object.keys(s.stages || {}).forEach(function (k) {
      var v = s.stages[k];
      lines.push((k + '                ').slice(0, 16) + (' ' + v.median.toFixed(2)).padStart(7) +
        (' ' + v.p95.toFixed(2)).padStart(7));
    });
    if (s.js) lines.push('page JS / camera frame ' + s.js.perCameraFrameMs.toFixed(3) + ' ms');
    box.textContent = lines.join('\n');
  }

  // ---- start ---------------------------------------------------------------
  function loadProgram(onReadyToRun) {
    var variant = (te.variant = pickVariant());
    var dir = variant + '/';
    setText('variant', variant + (variant === 'plain' ? ' (no threads: the page is not ' +
      'cross-origin isolated, or no WebAssembly SIMD)' : ''));
    window.Module = {
      canvas: $('canvas'),
      locateFile: function (path) { return dir + path; },
      print: function (t) { console.log(t); },
      printErr: function (t) { console.warn(t); },
      onRuntimeInitialized: function () { runtimeReady = true; onReadyToRun(variant); },
      teOnError: showError,
      teOnStatus: function (t) { setText('status', t); },
      teOnReady: function () { started = true; resolveReady(te); },
      teOnResult: function (t) { if (te.onResult) te.onResult(t); },
      onAbort: function (what) { showError('thirdeye-web stopped: ' + what); },
    };
    var s = document.createElement('script');
    s.src = dir + 'thirdeye-web.js';
    s.onerror = function () { showError('cannot load ' + s.src + ' (run make web)'); };
    document.body.appendChild(s);
  }

  async function startDemo(variant) {
    var demo = params.get('demo') || 'shadow';
    setText('title', 'ThirdEye: ' + demo);
    var args = ['--demo', demo, '--variant', variant];
    params.getAll('config').forEach(function (c) { args.push('--config', '/configs/' + c); });
    params.getAll('set').forEach(function (s) { args.push('--set', s); });
    var calibration = params.get('calibration');
    if (calibration) {
      var data = await fetchCalibration(calibration);
      if (data) {
        var name = calibration.split(/[?#]/)[0].split('/').pop() || 'calibration.yml';
        Module.FS.mkdirTree('/calibration');
        Module.FS.writeFile('/calibration/' + name, data);
        args.push('--calibration', '/calibration/' + name, '--calibration-url', calibration);
      }
    }
    if (cameraWanted()) {
      try {
        Module.teCamera = await openCamera();
      } catch (e) {
        var why = e && e.teWhy ? e.teWhy : String(e);
        offerSynthetic(why);
        showError('camera: ' + why);
        return;
      }
    }
    Module.callMain(args);
  }

  if (page === 'demo') {
    loadProgram(function (variant) { startDemo(variant).catch(function (e) { showError(String(e)); }); });
    setInterval(drawStats, 500);
    var toggle = $('stats-toggle');
    if (toggle) toggle.onclick = function () { $('stats').hidden = !$('stats').hidden; };
    var cameraLink = $('use-camera');
    if (cameraLink) {
      var p = new URLSearchParams(location.search);
      var sets = p.getAll('set').filter(function (s) { return !/^\s*input\.mode\s*=/.test(s); });
      p.delete('set');
      sets.forEach(function (s) { p.append('set', s); });
      p.append('set', 'input.mode=camera');
      cameraLink.href = location.pathname + '?' + p.toString();
    }
  } else if (page === 'bench') {
    var result = null;
    te.bench = new Promise(function (res) {
      te.onResult = function (text) {
        result = text;
        $('result').textContent = JSON.stringify(JSON.parse(text), null, 2);
        $('copy').disabled = false;
        res(JSON.parse(text));
      };
    });
    $('copy').onclick = function () {
      var done = function () { setText('copied', 'copied'); };
      if (navigator.clipboard && navigator.clipboard.writeText)
        navigator.clipboard.writeText(result).then(done, function () {
          var r = document.createRange();
          r.selectNodeContents($('result'));
          getSelection().removeAllRanges();
          getSelection().addRange(r);
          document.execCommand('copy');
          done();
        });
    };
    loadProgram(function (variant) {
      var spec = params.get('spec') || 'objects=1,10,100&frames=60&width=1280&height=720';
      $('spec').textContent = spec;
      var run = function () {
        $('start').disabled = true;
        started = true;
        resolveReady(te);
        Module.callMain(['--bench', spec, '--variant', variant]);
      };
      $('start').disabled = false;
      $('start').onclick = run;
      if (params.get('autostart') !== null) run();
    });
  } else if (page === 'index') {
    fetch('demos.json').then(function (r) { return r.json(); }).then(function (demos) {
      var list = $('demos');
      demos.forEach(function (d) {
        var li = document.createElement('li');
        li.innerHTML = '<a></a> <span></span> (<a class="camera">camera</a>)';
        li.firstChild.href = 'demo.html?demo=' + encodeURIComponent(d.name);
        li.firstChild.textContent = d.name;
        li.querySelector('span').textContent = d.description;
        li.querySelector('.camera').href = 'demo.html?demo=' + encodeURIComponent(d.name) +
          '&set=input.mode=camera';
        list.appendChild(li);
      });
    }).catch(function (e) { showError('cannot read demos.json: ' + e.message); });
    setText('variant', pickVariant());
  }
})();
