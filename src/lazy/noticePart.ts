// Lazy part: where the notice over p1 goes (off the handles and tick labels), loaded with the first lab.
export { placeNotice } from '../view/noticePlace';
