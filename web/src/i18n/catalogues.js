// Every string catalogue, one JSON file per namespace and language (web/src/i18n/locales/<lang>/<ns>.json).
// Each part of the app owns its namespace, so translators and developers edit one small file at a time.
// A node test holds every language to English's keys and placeholders.
import enCommon from './locales/en/common.json' with { type: 'json' };
import jaCommon from './locales/ja/common.json' with { type: 'json' };
import enCounts from './locales/en/counts.json' with { type: 'json' };
import jaCounts from './locales/ja/counts.json' with { type: 'json' };
import enErrors from './locales/en/errors.json' with { type: 'json' };
import jaErrors from './locales/ja/errors.json' with { type: 'json' };
import enExhibit from './locales/en/exhibit.json' with { type: 'json' };
import jaExhibit from './locales/ja/exhibit.json' with { type: 'json' };
import enKeyposes from './locales/en/keyposes.json' with { type: 'json' };
import jaKeyposes from './locales/ja/keyposes.json' with { type: 'json' };
import enKiosk from './locales/en/kiosk.json' with { type: 'json' };
import jaKiosk from './locales/ja/kiosk.json' with { type: 'json' };
import enLearn from './locales/en/learn.json' with { type: 'json' };
import jaLearn from './locales/ja/learn.json' with { type: 'json' };
import enLowdim from './locales/en/lowdim.json' with { type: 'json' };
import jaLowdim from './locales/ja/lowdim.json' with { type: 'json' };
import enRigs from './locales/en/rigs.json' with { type: 'json' };
import jaRigs from './locales/ja/rigs.json' with { type: 'json' };
import enStudio from './locales/en/studio.json' with { type: 'json' };
import jaStudio from './locales/ja/studio.json' with { type: 'json' };
import enStudy from './locales/en/study.json' with { type: 'json' };
import jaStudy from './locales/ja/study.json' with { type: 'json' };
import enStyle from './locales/en/style.json' with { type: 'json' };
import jaStyle from './locales/ja/style.json' with { type: 'json' };
import enVideo from './locales/en/video.json' with { type: 'json' };
import jaVideo from './locales/ja/video.json' with { type: 'json' };

export const LANGUAGES = ['en', 'ja'];

/** @type {Record<string, string>} */
export const LANGUAGE_NAMES = { en: 'English', ja: '日本語' };

export const CATALOGUES = {
  en: { common: enCommon, counts: enCounts, errors: enErrors, exhibit: enExhibit, keyposes: enKeyposes, kiosk: enKiosk, learn: enLearn, lowdim: enLowdim, rigs: enRigs, studio: enStudio, study: enStudy, style: enStyle, video: enVideo },
  ja: { common: jaCommon, counts: jaCounts, errors: jaErrors, exhibit: jaExhibit, keyposes: jaKeyposes, kiosk: jaKiosk, learn: jaLearn, lowdim: jaLowdim, rigs: jaRigs, studio: jaStudio, study: jaStudy, style: jaStyle, video: jaVideo },
};
