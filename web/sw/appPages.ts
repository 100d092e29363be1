/**
 * The navigations the offline worker answers with the app's page: the scope's own folder and its index.html,
 * with any query (`?embed`, `?crowd=N`). Nothing below or beside the folder: a course site's other pages stay
 * the site's, online and offline.
 */
export function appPagePattern(scope: string): RegExp {
  const folder = new URL(scope).pathname.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');
  return new RegExp(`^${folder}(index\\.html)?(\\?.*)?$`);
}
