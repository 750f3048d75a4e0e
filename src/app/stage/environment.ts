import * as THREE from 'three';
import { RoomEnvironment } from 'three/examples/jsm/environments/RoomEnvironment.js';

/**
 * The set: a calm vertical gradient behind, a floor that fades into it and takes the shadows, a soft
 * contact shadow under the feet, and studio lighting (hemisphere, warm key with soft shadows, cool fill,
 * rim from behind) plus a dim room environment for gentle reflections. Everything is generated here; no
 * image or HDR file is fetched.
 */
export interface StageEnvironment {
  /** Keeps the key light's shadow box on the figures and the contact shadow under the avatar. */
  follow(center: THREE.Vector3, radius: number, feet: THREE.Vector3, size: number): void;
  dispose(): void;
}

const TOP = '#eef1f6';
const MID = '#e2e7ee';
const BOTTOM = '#c9d1dc';
const FLOOR = 0xd3d9e2;

export function buildEnvironment(renderer: THREE.WebGLRenderer, scene: THREE.Scene): StageEnvironment {
  const disposables: { dispose: () => void }[] = [];
  renderer.outputColorSpace = THREE.SRGBColorSpace;
  renderer.toneMapping = THREE.NeutralToneMapping;
  renderer.toneMappingExposure = 1.0;
  renderer.shadowMap.enabled = true;
  renderer.shadowMap.type = THREE.PCFShadowMap;

  const bg = gradientTexture(
    [
      [0, TOP],
      [0.55, MID],
      [1, BOTTOM],
    ],
    4,
    512,
    false,
  );
  scene.background = bg;
  disposables.push(bg);

  const pmrem = new THREE.PMREMGenerator(renderer);
  const room = new RoomEnvironment();
  const envMap = pmrem.fromScene(room, 0.04).texture;
  scene.environment = envMap;
  scene.environmentIntensity = 0.35;
  room.dispose();
  pmrem.dispose();
  disposables.push(envMap);

  const hemi = new THREE.HemisphereLight(0xf4f7ff, 0xb9ab9c, 1.1);
  scene.add(hemi);

  const key = new THREE.DirectionalLight(0xfff2e2, 2.4);
  key.castShadow = true;
  key.shadow.mapSize.set(2048, 2048);
  key.shadow.bias = -0.0004;
  key.shadow.normalBias = 0.025;
  key.shadow.radius = 5;
  key.shadow.camera.near = 0.5;
  key.shadow.camera.far = 14;
  scene.add(key, key.target);
  const KEY_OFFSET = new THREE.Vector3(-2.2, 4.2, 3.2);

  const fill = new THREE.DirectionalLight(0xdbe6ff, 0.7);
  fill.position.set(3, 2, 2.5);
  const rim = new THREE.DirectionalLight(0xffffff, 1.6);
  rim.position.set(1.2, 3.2, -3.6);
  scene.add(fill, rim);

  const floorGeo = new THREE.CircleGeometry(7, 96).rotateX(-Math.PI / 2);
  const floorFade = radialTexture([
    [0, '#ffffff'],
    [0.3, '#ffffff'],
    [1, '#000000'],
  ]);
  const floorMat = new THREE.MeshStandardMaterial({
    color: FLOOR,
    roughness: 0.92,
    metalness: 0,
    alphaMap: floorFade,
    transparent: true,
    depthWrite: false,
  });
  const floor = new THREE.Mesh(floorGeo, floorMat);
  floor.receiveShadow = true;
  floor.name = 'decorum-floor';
  floor.renderOrder = -2;
  scene.add(floor);
  disposables.push(floorGeo, floorFade, floorMat);

  // A soft darkening right under the figure grounds it even where the key light's shadow falls behind.
  const blobTex = radialTexture([
    [0, 'rgba(0,0,0,0.55)'],
    [0.45, 'rgba(0,0,0,0.22)'],
    [1, 'rgba(0,0,0,0)'],
  ]);
  const blobGeo = new THREE.PlaneGeometry(1, 1).rotateX(-Math.PI / 2);
  const blobMat = new THREE.MeshBasicMaterial({
    map: blobTex,
    transparent: true,
    depthWrite: false,
    toneMapped: false,
  });
  const blob = new THREE.Mesh(blobGeo, blobMat);
  blob.position.y = 0.002;
  blob.renderOrder = -1;
  scene.add(blob);
  disposables.push(blobTex, blobGeo, blobMat);

  return {
    follow(center, radius, feet, size) {
      key.target.position.set(center.x, 0.8, center.z);
      key.position.copy(key.target.position).add(KEY_OFFSET);
      const cam = key.shadow.camera;
      const r = Math.max(1.2, radius);
      if (cam.right !== r) {
        cam.left = -r;
        cam.right = r;
        cam.top = r;
        cam.bottom = -r;
        cam.updateProjectionMatrix();
      }
      blob.position.x = feet.x;
      blob.position.z = feet.z;
      blob.scale.set(0.52 * size, 1, 0.4 * size);
    },
    dispose() {
      scene.remove(hemi, key, key.target, fill, rim, floor, blob);
      key.shadow.dispose();
      disposables.forEach((d) => d.dispose());
      scene.background = null;
      scene.environment = null;
    },
  };
}

function gradientTexture(stops: [number, string][], w: number, h: number, radial: boolean): THREE.CanvasTexture {
  const c = document.createElement('canvas');
  c.width = w;
  c.height = h;
  const g = c.getContext('2d')!;
  const grad = radial
    ? g.createRadialGradient(w / 2, h / 2, 0, w / 2, h / 2, w / 2)
    : g.createLinearGradient(0, 0, 0, h);
  for (const [t, col] of stops) grad.addColorStop(t, col);
  g.fillStyle = grad;
  g.fillRect(0, 0, w, h);
  const tex = new THREE.CanvasTexture(c);
  tex.colorSpace = THREE.SRGBColorSpace;
  return tex;
}

function radialTexture(stops: [number, string][]): THREE.CanvasTexture {
  const tex = gradientTexture(stops, 256, 256, true);
  tex.colorSpace = THREE.NoColorSpace;
  return tex;
}
