// The page's data: one JSON object embedded in <script id="regrip-data">, written by
// `regrip view` (src/app/viewer/view_data.cpp). Format documented in docs/viewer.md.
export const FORMAT_NAME = 'regrip-view';
export const FORMAT_MAJOR = 1;

/// Parses and checks the embedded data. Throws an Error with a readable message.
export function readData(doc) {
  const el = doc.getElementById('regrip-data');
  if (!el) throw new Error('the page holds no data (script#regrip-data is missing)');
  let data;
  try {
    data = JSON.parse(el.textContent);
  } catch (e) {
    throw new Error(`the embedded data is not JSON: ${e.message}`);
  }
  const format = typeof data?.format === 'string' ? data.format : '';
  const [name, major] = format.split('/');
  if (name !== FORMAT_NAME) throw new Error(`the embedded data has format '${format}', not ${FORMAT_NAME}/${FORMAT_MAJOR}`);
  if (Number(major) !== FORMAT_MAJOR) {
    throw new Error(`the embedded data is ${format}; this page reads ${FORMAT_NAME}/${FORMAT_MAJOR}`);
  }
  if (!data.meshes || !Array.isArray(data.objects)) throw new Error('the embedded data has no meshes/objects');
  return data;
}
