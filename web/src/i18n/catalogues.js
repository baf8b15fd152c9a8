// Every string catalogue, one JSON file per namespace and language (web/src/i18n/locales/<lang>/<ns>.json).
// Each part of the app owns its namespace, so translators and developers edit one small file at a time.
// A node test holds every language to English's keys and placeholders.
import enCommon from './locales/en/common.json' with { type: 'json' };
import jaCommon from './locales/ja/common.json' with { type: 'json' };
import enRigs from './locales/en/rigs.json' with { type: 'json' };
import jaRigs from './locales/ja/rigs.json' with { type: 'json' };

export const LANGUAGES = ['en', 'ja'];

export const LANGUAGE_NAMES = { en: 'English', ja: '日本語' };

export const CATALOGUES = {
  en: { common: enCommon, rigs: enRigs },
  ja: { common: jaCommon, rigs: jaRigs },
};
