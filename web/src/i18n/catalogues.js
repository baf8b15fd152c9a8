// Every string catalogue, one JSON file per namespace and language (web/src/i18n/locales/<lang>/<ns>.json).
// Each part of the app owns its namespace, so translators and developers edit one small file at a time.
// A node test holds every language to English's keys and placeholders.
import enCommon from './locales/en/common.json' with { type: 'json' };
import jaCommon from './locales/ja/common.json' with { type: 'json' };
import enErrors from './locales/en/errors.json' with { type: 'json' };
import jaErrors from './locales/ja/errors.json' with { type: 'json' };
import enKeyposes from './locales/en/keyposes.json' with { type: 'json' };
import jaKeyposes from './locales/ja/keyposes.json' with { type: 'json' };
import enLowdim from './locales/en/lowdim.json' with { type: 'json' };
import jaLowdim from './locales/ja/lowdim.json' with { type: 'json' };
import enStudio from './locales/en/studio.json' with { type: 'json' };
import jaStudio from './locales/ja/studio.json' with { type: 'json' };
import enStyle from './locales/en/style.json' with { type: 'json' };
import jaStyle from './locales/ja/style.json' with { type: 'json' };
import enVideo from './locales/en/video.json' with { type: 'json' };
import jaVideo from './locales/ja/video.json' with { type: 'json' };

export const LANGUAGES = ['en', 'ja'];

export const LANGUAGE_NAMES = { en: 'English', ja: '日本語' };

export const CATALOGUES = {
  en: { common: enCommon, studio: enStudio, keyposes: enKeyposes, video: enVideo, lowdim: enLowdim, style: enStyle, errors: enErrors },
  ja: { common: jaCommon, studio: jaStudio, keyposes: jaKeyposes, video: jaVideo, lowdim: jaLowdim, style: jaStyle, errors: jaErrors },
};
