// Lets node import web modules as Vite does: '@shared/x.json' resolves to shared/x.json and JSON is imported as
// a module's default export. Import this first, then the modules under test with a dynamic import().
import { register } from 'node:module';

const hooks = `
const shared = ${JSON.stringify(new URL('../../../shared/', import.meta.url).href)};
export async function resolve(specifier, context, next) {
  if (specifier.startsWith('@shared/')) return { url: shared + specifier.slice(8), shortCircuit: true };
  return next(specifier, context);
}
export async function load(url, context, next) {
  if (url.endsWith('.json')) {
    const { source } = await next(url, { ...context, format: 'json', importAttributes: { type: 'json' } });
    return { format: 'module', source: 'export default ' + source, shortCircuit: true };
  }
  return next(url, context);
}`;
register(`data:text/javascript,${encodeURIComponent(hooks)}`);
