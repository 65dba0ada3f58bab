// facedrive's web viewer: the face.glb beside this page (written by `facedrive view`),
// its morph-target animation played at the file's own frame times, orbit controls, play
// and a frame scrubber. ?frame=K shows frame K, paused; ?bare hides the controls (the
// tests' screenshots). #status says "ready ..." or the errors, for the tests to read.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';

const status = document.getElementById('status');
const errors = [];
function report(message) {
  errors.push(String(message));
  status.dataset.state = 'error';
  status.textContent = errors.join('\n');
}
window.addEventListener('error', (event) => report(event.message));
window.addEventListener('unhandledrejection', (event) => report(event.reason));

const params = new URLSearchParams(window.location.search);
if (params.has('bare')) document.body.classList.add('bare');
const canvas = document.getElementById('view');
const playButton = document.getElementById('play');
const scrub = document.getElementById('scrub');
const timeText = document.getElementById('time');

const renderer = new THREE.WebGLRenderer({ canvas, antialias: true });
renderer.setPixelRatio(window.devicePixelRatio);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0.16, 0.17, 0.19);  // as `facedrive render`
// Vertical field of view 0.5 rad, as `facedrive render`'s camera, so that frames compare.
const kFovY = 0.5;
const camera = new THREE.PerspectiveCamera(THREE.MathUtils.radToDeg(kFovY), 1, 0.01, 100);
scene.add(new THREE.AmbientLight(0xffffff, 0.6));
const light = new THREE.DirectionalLight(0xffffff, 2.2);
light.position.set(0.3, 0.4, 1);
camera.add(light);
scene.add(camera);
const controls = new OrbitControls(camera, canvas);

let mesh = null, times = [0], weights = null, targetCount = 0;
let frameBox = null;
let playing = !params.has('frame'), clockTime = 0, lastNow = null;

// The camera of `facedrive render --view front`: the rest box's bounding sphere, seen
// along +Z, filling the narrower of the two angles.
function frameCamera() {
  const width = window.innerWidth, height = window.innerHeight;
  renderer.setSize(width, height, false);
  camera.aspect = width / height;
  if (frameBox) {
    const centre = frameBox.getCenter(new THREE.Vector3());
    const radius = 0.5 * frameBox.getSize(new THREE.Vector3()).length();
    const fit = Math.min(kFovY, 2 * Math.atan(Math.tan(kFovY / 2) * camera.aspect));
    const distance = (radius / Math.sin(fit / 2)) * 0.9;
    camera.position.copy(centre).add(new THREE.Vector3(0, 0, distance));
    camera.near = 0.05 * distance;
    camera.far = distance + 3 * radius;
    controls.target.copy(centre);
    camera.lookAt(centre);
  }
  camera.updateProjectionMatrix();
}
window.addEventListener('resize', frameCamera);

// The weights at time t: linear between the two samples around it (the file's LINEAR).
function showTime(t) {
  if (!weights) return;
  const last = times.length - 1;
  let k = 0;
  while (k < last && times[k + 1] <= t) ++k;
  const next = Math.min(k + 1, last);
  const span = times[next] - times[k];
  const f = span > 0 ? Math.min(1, Math.max(0, (t - times[k]) / span)) : 0;
  for (let j = 0; j < targetCount; ++j)
    mesh.morphTargetInfluences[j] = (1 - f) * weights[k * targetCount + j] + f * weights[next * targetCount + j];
  scrub.value = String(f < 0.5 ? k : next);
  timeText.textContent = `frame ${scrub.value} / ${last}, ${t.toFixed(3)} s`;
}

function showFrame(k) {
  clockTime = times[k];
  showTime(clockTime);
}

playButton.addEventListener('click', () => {
  playing = !playing;
  playButton.textContent = playing ? 'Pause' : 'Play';
  lastNow = null;
});
scrub.addEventListener('input', () => {
  playing = false;
  playButton.textContent = 'Play';
  showFrame(Number(scrub.value));
});

new GLTFLoader().load(
  'face.glb',
  (gltf) => {
    gltf.scene.traverse((object) => {
      if (object.isMesh && !mesh) mesh = object;
    });
    if (!mesh) return report('face.glb: no mesh');
    mesh.material = new THREE.MeshLambertMaterial({ color: new THREE.Color(0.86, 0.7, 0.6), side: THREE.DoubleSide });
    scene.add(gltf.scene);
    gltf.scene.updateMatrixWorld(true);
    // The rest pose's box (a geometry's own box grows with its morph targets).
    frameBox = new THREE.Box3().setFromBufferAttribute(mesh.geometry.attributes.position).applyMatrix4(mesh.matrixWorld);
    const track = gltf.animations.length ? gltf.animations[0].tracks.find((t) => t.name.endsWith('.morphTargetInfluences')) : null;
    targetCount = mesh.morphTargetInfluences ? mesh.morphTargetInfluences.length : 0;
    if (track && targetCount > 0) {
      times = Array.from(track.times);
      weights = track.values;
    }
    scrub.max = String(times.length - 1);
    frameCamera();
    const requested = params.has('frame') ? Number.parseInt(params.get('frame'), 10) : 0;
    if (!(requested >= 0 && requested < times.length)) return report(`frame ${params.get('frame')}: the animation has ${times.length} frames`);
    playButton.textContent = playing ? 'Pause' : 'Play';
    showFrame(requested);
    renderer.setAnimationLoop(render);
    status.dataset.state = 'ready';
    status.textContent = `ready: ${times.length} frames, ${targetCount} morph targets, frame ${requested}`;
  },
  undefined,
  (error) => report(`face.glb: ${error.message || error}`),
);

function render(now) {
  if (playing && weights) {
    if (lastNow !== null) clockTime += (now - lastNow) / 1000;
    const duration = times[times.length - 1];
    if (clockTime > duration) clockTime = duration > 0 ? clockTime % duration : 0;
    showTime(clockTime);
  }
  lastNow = now;
  controls.update();
  renderer.render(scene, camera);
}
