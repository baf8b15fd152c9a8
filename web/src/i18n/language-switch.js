// The language switch: a select of the languages we have, each named in its own language.
import { language, onLanguageChanged, setLanguage, t } from './i18n.js';
import { LANGUAGE_NAMES, LANGUAGES } from './catalogues.js';

/**
 * Fill `select` with the languages and switch on change; it follows switches made elsewhere.
 * @param {HTMLSelectElement} select
 */
export function mountLanguageSwitch(select) {
  for (const code of LANGUAGES) select.append(new Option(LANGUAGE_NAMES[code], code));
  const show = () => {
    select.value = language();
    select.setAttribute('aria-label', t('common:language'));
    select.title = t('common:language');
  };
  select.addEventListener('change', () => setLanguage(select.value));
  onLanguageChanged(show);
  show();
  return select;
}
