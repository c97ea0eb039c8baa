// The viewer's JSON API (crates/viewer/src/lib.rs). A token given in the page address
// (`#token=...`) is sent as a bearer token; the fragment never reaches the server's logs.

const token = new URLSearchParams(location.hash.slice(1)).get('token');

function headers(extra = {}) {
  return token ? { ...extra, Authorization: `Bearer ${token}` } : extra;
}

async function answer(response) {
  const body = await response.json().catch(() => ({ error: response.statusText }));
  if (!response.ok) {
    throw new Error(body.error || `HTTP ${response.status}`);
  }
  return body;
}

async function get(path) {
  return answer(await fetch(path, { headers: headers() }));
}

export const api = {
  info: () => get('/api/info'),
  grasps: (object) => get(`/api/objects/${encodeURIComponent(object)}/grasps`),
  mesh: (object) => get(`/api/objects/${encodeURIComponent(object)}/mesh`),
  grasp: (object, id) => get(`/api/objects/${encodeURIComponent(object)}/grasps/${id}`),
  replay: (index) => get(`/api/replays/${index}`),
  review: async (id, review, reason) =>
    answer(
      await fetch(`/api/grasps/${id}/review`, {
        method: 'POST',
        headers: headers({ 'Content-Type': 'application/json' }),
        body: JSON.stringify(reason ? { review, reason } : { review }),
      }),
    ),
};
