// A stand-in for jatos.js (JATOS cannot be installed here), served by e2e/support/study-server.js where JATOS
// would serve its own: the calls the study page makes (onLoad, urlQueryParameters, ids, studySessionData,
// setStudySessionData, appendResultData, endStudy, endStudyAndRedirect) over HTTP to that server, each
// promise settling with the server's answer as JATOS's do.
(() => {
  const call = async (method, path, body) => {
    const response = await fetch(`/jatos-standin/${path}`, { method, body: body === undefined ? undefined : body, headers: { 'Content-Type': 'text/plain' } });
    if (!response.ok) throw `JATOS answered ${response.status}`;  // jatos.js rejects with a string
    return response;
  };
  const query = Object.fromEntries(new URLSearchParams(location.search));
  const jatos = {
    studyId: 7, componentId: 1, batchId: 1, workerId: query.jatosWorkerId ?? '41', studyResultId: query.srid ?? '1001',
    urlQueryParameters: query,
    studySessionData: {},
    // As jatos.js: it starts on the window's load event (a page that adds it later never sees it start).
    onLoad(callback) {
      started.then(callback);
    },
    setStudySessionData(data) {
      jatos.studySessionData = data;
      return call('PUT', 'session', JSON.stringify(data));
    },
    appendResultData(text) {
      return call('POST', 'result', text);
    },
    endStudy(successful = true, message = '') {
      return call('POST', 'end', JSON.stringify({ successful, message })).then(() => location.assign('/complete/jatos-end'));
    },
    endStudyAndRedirect(url, successful = true, message = '') {
      return call('POST', 'end', JSON.stringify({ successful, message, url })).then(() => location.assign(url));
    },
  };
  const started = new Promise((resolve) => window.addEventListener('load', () => {
    call('GET', 'session').then((r) => r.json()).then((data) => {
      jatos.studySessionData = data;
      resolve();
    });
  }));
  window.jatos = jatos;
})();
