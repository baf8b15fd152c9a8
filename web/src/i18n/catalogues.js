// Every string catalogue, one JSON file per namespace and language (web/src/i18n/locales/<lang>/<ns>.json).
// Each part of the app owns its namespace, so translators and developers edit one small file at a time.
// A node test holds every language to English's keys and placeholders.
import enCommon from './locales/en/common.json' with { type: 'json' };
import jaCommon from './locales/ja/common.json' with { type: 'json' };
import enCounts from './locales/en/counts.json' with { type: 'json' };
import jaCounts from './locales/ja/counts.json' with { type: 'json' };
import enExhibit from './locales/en/exhibit.json' with { type: 'json' };
import jaExhibit from './locales/ja/exhibit.json' with { type: 'json' };
import enKiosk from './locales/en/kiosk.json' with { type: 'json' };
import jaKiosk from './locales/ja/kiosk.json' with { type: 'json' };
import enLearn from './locales/en/learn.json' with { type: 'json' };
import jaLearn from './locales/ja/learn.json' with { type: 'json' };
import enStudy from './locales/en/study.json' with { type: 'json' };
import jaStudy from './locales/ja/study.json' with { type: 'json' };

export const LANGUAGES = ['en', 'ja'];

export const LANGUAGE_NAMES = { en: 'English', ja: '日本語' };

export const CATALOGUES = {
  en: { common: enCommon, counts: enCounts, exhibit: enExhibit, kiosk: enKiosk, learn: enLearn, study: enStudy },
  ja: { common: jaCommon, counts: jaCounts, exhibit: jaExhibit, kiosk: jaKiosk, learn: jaLearn, study: jaStudy },
};
